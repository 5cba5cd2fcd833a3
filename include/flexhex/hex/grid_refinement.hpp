#pragma once
/// A refinement of a quantization q into a finer one q' that subdivides every coarse grid cell
/// (issue #11 item 3, block-structured meshes): along every coarse grid edge the refinement
/// puts n ≥ 1 fine edges. `breaks` lists, for one running direction of a T-mesh element, the
/// fine position of every coarse grid point 0 … Q (Q + 1 strictly increasing entries, from 0
/// to the fine length Q'). Placement (placement.hpp) uses it to put the fine grid point X at
/// the fractional coarse position x + (X − breaks[x]) / (breaks[x+1] − breaks[x]) of its
/// element, so that the fine mesh subdivides the coarse cells as the seamless map places them
/// (a coarse cell's fine vertices are at coarse cell + (i/n_u, j/n_v, k/n_w)).

#include <array>
#include <cstdint>
#include <vector>

#include "flexhex/hex/sheets.hpp"
#include "flexhex/quant/quantization.hpp"

namespace flexhex::hex {

struct GridRefinement {
  /// Per T-mesh arc (from → to).
  core::IdVector<core::ArcId, std::vector<long>> arc;
  /// Per T-mesh patch, along its running directions S (side 0) and T (side 3 ≡ side 1).
  core::IdVector<core::PatchId, std::array<std::vector<long>, 2>> patch;
  /// Per T-mesh block, along its chart axes u, v, w; empty for a block without hexes.
  core::IdVector<core::BlockId, std::array<std::vector<long>, 3>> block;
};

/// A fine quantization with the refinement that produced it.
struct RefinedQuantization {
  quant::Quantization q;  ///< Σ of n_s over the arc's coarse edges (0 stays 0)
  GridRefinement refinement;
};

/// Refines the coarse quantization q (coarse = buildHexConnectivity(tm, q), sheets of it) by
/// n (per sheet, each ≥ 1). Zero arcs stay zero, so the collapsed structure is kept, and since
/// the breakpoints of every element come from the same sheets, opposite patch sides and every
/// block's box edges agree (checked: core::Error(kInternal) otherwise).
RefinedQuantization refineQuantization(const tmesh::TMesh& tm, const quant::Quantization& q,
                                       const HexConnectivity& coarse,
                                       const SheetDecomposition& sheets, const SheetCountVector& n);

/// Per fine hex (fine = buildHexConnectivity(tm, refined.q)): the index of the coarse hex
/// (layout block) it lies in, from its block and its cell in the block's fine grid.
core::IdVector<HexId, HexId> coarseHexOf(const tmesh::TMesh& tm, const quant::Quantization& q,
                                         const HexConnectivity& coarse,
                                         const RefinedQuantization& refined,
                                         const HexConnectivity& fine);

/// Fraction (∈ [0, 1]) of the coarse length at fine position `fine` (0 ≤ fine ≤ breaks.back()),
/// for breakpoints as in GridRefinement. The coarse grid points map to x / Q exactly.
[[nodiscard]] double refinedFraction(const std::vector<long>& breaks, long fine);

}  // namespace flexhex::hex
