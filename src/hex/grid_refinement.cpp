// Refining a quantization by per-sheet counts (hex/grid_refinement.hpp).
#include "flexhex/hex/grid_refinement.hpp"

#include <algorithm>
#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"

namespace flexhex::hex {
namespace {

/// Breakpoints along a patch side: its arcs' breakpoints in the side's running direction.
std::vector<long> sideBreaks(const tmesh::Patch& patch, int side,
                             const core::IdVector<core::ArcId, std::vector<long>>& arcBreaks) {
  std::vector<long> out{0};
  for (const tmesh::SideArc& sa : patch.sides[static_cast<std::size_t>(side)]) {
    const std::vector<long>& b = arcBreaks[sa.arc];
    const long offset = out.back();
    const std::size_t q = b.size() - 1;
    for (std::size_t i = 1; i <= q; ++i)
      out.push_back(offset + (sa.forward ? b[i] : b.back() - b[q - i]));
  }
  return out;
}

/// Index of the coarse interval [breaks[x], breaks[x+1]) that holds fine position `fine`.
std::size_t coarseIndex(const std::vector<long>& breaks, long fine) {
  const auto it = std::upper_bound(breaks.begin(), breaks.end(), fine);
  const std::size_t x =
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - breaks.begin(), 1) - 1);
  return std::min(x, breaks.size() - 2);
}

}  // namespace

double refinedFraction(const std::vector<long>& breaks, long fine) {
  core::require(breaks.size() >= 2, "refinedFraction: an element without coarse cells");
  const std::size_t x = coarseIndex(breaks, fine);
  const double q = static_cast<double>(breaks.size() - 1);
  const double within =
      static_cast<double>(fine - breaks[x]) / static_cast<double>(breaks[x + 1] - breaks[x]);
  return (static_cast<double>(x) + within) / q;
}

RefinedQuantization refineQuantization(const tmesh::TMesh& tm, const quant::Quantization& q,
                                       const HexConnectivity& coarse,
                                       const SheetDecomposition& sheets,
                                       const SheetCountVector& n) {
  core::require(q.size() == tm.arcs.size(), "refineQuantization: wrong number of arcs");
  core::require(n.size() == sheets.numSheets, "refineQuantization: one count per sheet");
  for (long v : n)
    if (v < 1)
      throw core::Error(core::ErrorCode::kInvalidArgument,
                        "a fine quantization of the layout must be strictly positive");
  RefinedQuantization out;
  GridRefinement& r = out.refinement;
  r.arc.resize(tm.arcs.size());
  for (core::ArcId a : tm.arcs.ids()) {
    std::vector<long>& b = r.arc[a];
    b.push_back(0);
    if (q[a] > 0) {
      const std::vector<HexVertexId> chain = coarse.arcChain(tm, a);
      for (std::size_t i = 0; i + 1 < chain.size(); ++i)
        b.push_back(b.back() + n[sheets.sheetOf(chain[i], chain[i + 1])]);
    }
  }
  // Built after the loop (a sized construction trips GCC 12's -Wnull-dereference here).
  for (const std::vector<long>& b : r.arc) out.q.push_back(b.back());
  r.patch.resize(tm.patches.size());
  for (core::PatchId p : tm.patches.ids()) {
    const tmesh::Patch& patch = tm.patches[p];
    for (int d = 0; d < 2; ++d) {
      std::vector<long> b = sideBreaks(patch, d == 0 ? 0 : 1, r.arc);
      // Opposite sides run through the same sheets (opposite edges of the same coarse quads).
      if (b != sideBreaks(patch, d == 0 ? 2 : 3, r.arc))
        throw core::Error(core::ErrorCode::kInternal,
                          "patch " + std::to_string(p.index()) +
                              ": opposite sides refine differently (sheets inconsistent)");
      r.patch[p][static_cast<std::size_t>(d)] = std::move(b);
    }
  }
  // Blocks: the width of every coarse column along each axis, from the hexes in it.
  r.block.resize(tm.blocks.size());
  for (HexId h : coarse.hexes.ids()) {
    const core::BlockId b = coarse.hexBlock[h];
    auto& breaks = r.block[b];
    if (breaks[0].empty()) {
      const core::Vec3i e = quant::blockExtent(tm, b, q);
      for (std::size_t a = 0; a < 3; ++a) breaks[a].assign(static_cast<std::size_t>(e[a]) + 1, 0);
    }
    for (std::size_t a = 0; a < 3; ++a) {
      // breaks temporarily holds the column widths at index cell + 1.
      long& width = breaks[a][static_cast<std::size_t>(coarse.hexCell[h][a]) + 1];
      const long nh = n[sheets.hexSheet[h][a]];
      if (width != 0 && width != nh)
        throw core::Error(core::ErrorCode::kInternal,
                          "block " + std::to_string(b.index()) +
                              ": one coarse column in two sheets (sheets inconsistent)");
      width = nh;
    }
  }
  for (core::BlockId b : tm.blocks.ids()) {
    auto& breaks = r.block[b];
    if (breaks[0].empty()) continue;
    const core::Vec3i fineExtent = quant::blockExtent(tm, b, out.q);
    for (std::size_t a = 0; a < 3; ++a) {
      for (std::size_t i = 1; i < breaks[a].size(); ++i) breaks[a][i] += breaks[a][i - 1];
      if (breaks[a].back() != fineExtent[a])
        throw core::Error(core::ErrorCode::kInternal,
                          "block " + std::to_string(b.index()) +
                              ": its box edges and its hexes refine differently");
    }
  }
  return out;
}

core::IdVector<HexId, HexId> coarseHexOf(const tmesh::TMesh& tm, const quant::Quantization& q,
                                         const HexConnectivity& coarse,
                                         const RefinedQuantization& refined,
                                         const HexConnectivity& fine) {
  // The coarse hexes of a block are consecutive, x fastest (buildHexConnectivity's order).
  core::IdVector<core::BlockId, std::size_t> first(tm.blocks.size(), SIZE_MAX);
  for (std::size_t h = coarse.hexes.size(); h-- > 0;)
    first[coarse.hexBlock[HexId::fromIndex(h)]] = h;
  core::IdVector<core::BlockId, core::Vec3i> extent(tm.blocks.size());
  for (core::BlockId b : tm.blocks.ids()) extent[b] = quant::blockExtent(tm, b, q);
  core::IdVector<HexId, HexId> out(fine.hexes.size());
  for (HexId h : fine.hexes.ids()) {
    const core::BlockId b = fine.hexBlock[h];
    const auto& breaks = refined.refinement.block[b];
    if (first[b] == SIZE_MAX || breaks[0].empty())
      throw core::Error(core::ErrorCode::kInternal, "fine hex " + std::to_string(h.index()) +
                                                        " in block " + std::to_string(b.index()) +
                                                        ", which has no coarse hex");
    const core::Vec3i& e = extent[b];
    core::Vec3i cell;
    for (std::size_t a = 0; a < 3; ++a)
      cell[a] = static_cast<long>(coarseIndex(breaks[a], fine.hexCell[h][a]));
    const HexId c = HexId::fromIndex(
        first[b] + static_cast<std::size_t>(cell[0] + e[0] * (cell[1] + e[1] * cell[2])));
    core::require(coarse.hexes.contains(c) && coarse.hexBlock[c] == b && coarse.hexCell[c] == cell,
                  "coarse hexes are not in block order");
    out[h] = c;
  }
  return out;
}

}  // namespace flexhex::hex
