#pragma once
/// Limits on what a quantization may ask for, checked before any allocation: the target hex
/// count must be finite, positive and at most QuantizeOptions::maxHexes, and the memory it
/// implies must fit into what this process may use (core/memory.hpp). Every problem is a
/// core::Error(kInvalidArgument) that says how much memory the request would need.

#include <cstddef>

#include "flexhex/quant/quantize.hpp"

namespace flexhex::quant {

/// Memory per hex of the target: peak-RSS slopes (/usr/bin/time, Release build) on
/// samples/hexalab/2017_cylinder-grid.hexex. `quantize` (verification included): 346 MiB at
/// 0.995·10⁶ hexes, 1210 MiB at 4.02·10⁶, ≈ 300 B/hex. `hexmesh` (quantization, placement,
/// untangling, writing): 53 MiB at 1.01·10⁵ hexes, 169 MiB at 4.07·10⁵, ≈ 397 B/hex. These are
/// estimates: the part that grows with the input's tets comes on top, other inputs differ.
inline constexpr double kQuantizeBytesPerHex = 300;
inline constexpr double kHexMeshBytesPerHex = 400;

/// The largest maxHexes accepted at all: hex counts are 64-bit sums of products of 64-bit arc
/// lengths, and 10¹² hexes would need hundreds of TiB anyway.
inline constexpr double kMaxHexesCeiling = 1e12;

/// Estimated peak memory (bytes) of a job with `hexes` hexes at `bytesPerHex`.
double estimatedBytes(double hexes, double bytesPerHex);

/// Throws core::Error(kInvalidArgument) unless `targetHexes` is finite, positive, at most
/// `maxHexes` (itself finite, positive, ≤ kMaxHexesCeiling) and its memory estimate at
/// `bytesPerHex` fits into `availableBytes` (0: not checked). `job` names the work in the
/// message ("quantizing", "hex meshing").
void checkTarget(double targetHexes, double maxHexes, double bytesPerHex,
                 std::size_t availableBytes, const char* job = "quantizing");

/// All checks of quantize() on its options, before any work: checkTarget at
/// kQuantizeBytesPerHex against core::availableMemoryBytes(), a finite positive time limit,
/// index bounds in order, a positive iteration limit. Throws core::Error(kInvalidArgument).
void checkQuantizeOptions(const QuantizeOptions& options);

}  // namespace flexhex::quant
