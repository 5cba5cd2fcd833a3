#pragma once
/// The whole job as one call, for the CLI and for library users: read → analyse → T-mesh →
/// quantize (and verify) → hex connectivity → placement → untangling → quality. Each stage is
/// its own module; this only strings them together and times them.

#include <filesystem>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/hex/placement.hpp"
#include "flexhex/hex/quality.hpp"
#include "flexhex/hex/untangle.hpp"
#include "flexhex/hex/verify.hpp"
#include "flexhex/mesh/seamless_map.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::pipeline {

/// An input with its analysis and T-mesh.
struct Prepared {
  mesh::SeamlessMap map;
  analysis::MapAnalysis analysis;
  tmesh::TMesh tm;
  double seconds = 0;
};

/// Analyses a map and builds its T-mesh from its walls. Throws core::Error: kNotSeamless /
/// kNotAligned from the analysis, kUnsupported if the map has no walls (tracing the T-mesh
/// from scratch is not implemented), kInvalidInput/kUnsupported from the T-mesh construction.
Prepared prepare(mesh::SeamlessMap map);
/// The same for a .hexex file (reader errors first).
Prepared prepare(const std::filesystem::path& input);

/// The verifier's options matching a quantization's mode and index bounds.
hex::VerifyOptions verifyOptionsFor(const quant::QuantizeOptions& options);

struct HexMeshOptions {
  quant::QuantizeOptions quantize;
  bool improve = true;
  hex::ImproveOptions improveOptions;
  /// A mesh is valid if no hex has a scaled Jacobian below this (default: not inverted, not
  /// degenerate).
  double minQuality = 1e-6;
};

struct HexMeshResult {
  quant::QuantizationResult quantization;
  hex::HexVerification verification;
  hex::PlacedHexMesh mesh;
  hex::HexQuality placedQuality, quality;
  hex::ImproveReport improve;
  std::size_t belowMinQuality = 0;
  struct Seconds {
    double quantize = 0, verify = 0, place = 0, improve = 0;
  } seconds;
  [[nodiscard]] bool valid() const { return belowMinQuality == 0; }
};

/// Quantizes, verifies and builds the hex mesh. Throws core::Error(kInvalidStructure) if the
/// quantization fails the independent verification — no mesh is built from it. An invalid
/// mesh (hexes below minQuality) is returned with valid() false: the caller decides whether
/// to write it.
HexMeshResult makeHexMesh(const Prepared& input, const HexMeshOptions& options);

}  // namespace flexhex::pipeline
