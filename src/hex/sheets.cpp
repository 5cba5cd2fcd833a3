// Sheets of the collapsed coarse layout and their fine counts (hex/sheets.hpp).
#include "flexhex/hex/sheets.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/core/rational.hpp"
#include "flexhex/hex/detail/union_find.hpp"
#include "flexhex/mesh/hex_mesh.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"

namespace flexhex::hex {
namespace {

std::uint64_t edgeKey(HexVertexId a, HexVertexId b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a.index()) << 32) | b.index();
}

/// The 4 edges of a hex along local axis a, as corner pairs.
constexpr std::array<std::array<std::array<int, 2>, 4>, 3> kAxisEdges{{
    {{{0, 1}, {3, 2}, {4, 5}, {7, 6}}},
    {{{0, 3}, {1, 2}, {4, 7}, {5, 6}}},
    {{{0, 4}, {1, 5}, {2, 6}, {3, 7}}},
}};

using detail::UnionFind;

/// One scale moves every sheet at once, so sheets of equal length step together and the count
/// can stay far from the target (a 5×5×5 layout: 8000 or 15 625 for 10 000). Each n_s may be
/// rounded the other way (to the other of ⌊λℓ_s⌋, ⌈λℓ_s⌉, never below 1): flip, one sheet at
/// a time, the flip that brings the count nearer the target at the smallest increase of the
/// objective Σ_e (n_s − λℓ_e)² (edges × the change of (n − λℓ_s)²), each sheet at most once.
void roundTowardsTarget(const SheetDecomposition& sheets, double scale, double target,
                        SheetCountVector& n) {
  core::IdVector<SheetId, std::vector<HexId>> hexesOf(sheets.numSheets);
  for (HexId h : sheets.hexSheet.ids())
    for (SheetId s : sheets.hexSheet[h])
      if (hexesOf[s].empty() || hexesOf[s].back() != h) hexesOf[s].push_back(h);
  auto product = [&](HexId h, SheetId changed, long value) {
    double p = 1;
    for (SheetId s : sheets.hexSheet[h]) p *= static_cast<double>(s == changed ? value : n[s]);
    return p;
  };
  double hexes = static_cast<double>(refinedHexCount(sheets, n));
  core::IdVector<SheetId, std::uint8_t> flipped(sheets.numSheets, 0);
  for (;;) {
    const double gap = std::abs(hexes - target);
    SheetId bestSheet;
    long bestValue = 0;
    double bestCost = 0, bestHexes = hexes;
    for (SheetId s : n.ids()) {
      if (flipped[s]) continue;
      const double x = scale * sheets.length[s];
      const long other = static_cast<double>(n[s]) < x ? n[s] + 1 : n[s] - 1;
      if (other < 1 || std::abs(static_cast<double>(other) - x) >= 1) continue;
      double h = hexes;
      for (HexId hex : hexesOf[s]) h += product(hex, s, other) - product(hex, s, n[s]);
      if (std::abs(h - target) >= gap) continue;
      const double d0 = static_cast<double>(n[s]) - x, d1 = static_cast<double>(other) - x;
      const double cost = static_cast<double>(sheets.edges[s]) * (d1 * d1 - d0 * d0);
      if (!bestSheet.isValid() || cost < bestCost) {
        bestSheet = s;
        bestValue = other;
        bestCost = cost;
        bestHexes = h;
      }
    }
    if (!bestSheet.isValid()) return;
    n[bestSheet] = bestValue;
    flipped[bestSheet] = 1;
    hexes = bestHexes;
  }
}

}  // namespace

SheetId SheetDecomposition::sheetOf(HexVertexId a, HexVertexId b) const {
  const auto it = edgeSheet.find(edgeKey(a, b));
  if (it == edgeSheet.end())
    throw core::Error(core::ErrorCode::kInternal, "vertices " + std::to_string(a.index()) +
                                                      " and " + std::to_string(b.index()) +
                                                      " span no edge of the coarse layout");
  return it->second;
}

SheetDecomposition findSheets(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                              const quant::Quantization& q, const HexConnectivity& coarse,
                              const std::vector<core::Vec3d>& layoutPositions) {
  core::require(coarse.hexBlock.size() == coarse.hexes.size(), "coarse connectivity incomplete");
  core::require(layoutPositions.size() == coarse.numVertices,
                "findSheets: one layout position per coarse vertex");
  // Edge ids in order of first appearance, with their summed length and count.
  std::unordered_map<std::uint64_t, std::uint32_t> edgeId;
  std::vector<double> lengthSum;
  std::vector<int> lengthCount;
  auto idOf = [&](HexVertexId a, HexVertexId b) {
    const auto [it, added] = edgeId.try_emplace(edgeKey(a, b), lengthSum.size());
    if (added) {
      lengthSum.push_back(0);
      lengthCount.push_back(0);
    }
    return it->second;
  };
  // Parametric units per object unit in each block (the map's local scale, so that a sizing
  // field in the map carries over): ∛(box volume / object volume of its tets).
  core::IdVector<core::BlockId, double> blockScale(tm.blocks.size(), 0.0);
  for (core::BlockId b : tm.blocks.ids()) {
    const core::Vec3d size =
        core::toDouble(tm.blocks[b].boxMax) - core::toDouble(tm.blocks[b].boxMin);
    double object = 0;
    for (core::TetId t : tm.blocks[b].tets) {
      const auto& v = map.mesh.tetVertices(t);
      const core::Vec3d x0 = map.mesh.position(v[0]);
      object += std::abs(core::dot(
                    map.mesh.position(v[1]) - x0,
                    core::cross(map.mesh.position(v[2]) - x0, map.mesh.position(v[3]) - x0))) /
                6.0;
    }
    const double param = size[0] * size[1] * size[2];
    if (object > 0 && param > 0) blockScale[b] = std::cbrt(param / object);
  }
  double meanScale = 0;
  for (double s : blockScale) meanScale += s;
  meanScale = tm.blocks.empty() ? 1.0 : meanScale / static_cast<double>(tm.blocks.size());
  core::IdVector<HexId, std::array<std::uint32_t, 3>> hexEdge(coarse.hexes.size());
  for (HexId h : coarse.hexes.ids()) {
    const Hex& hex = coarse.hexes[h];
    const double scale =
        blockScale[coarse.hexBlock[h]] > 0 ? blockScale[coarse.hexBlock[h]] : meanScale;
    for (std::size_t a = 0; a < 3; ++a)
      for (const auto& [c0, c1] : kAxisEdges[a]) {
        const HexVertexId v0 = hex[static_cast<std::size_t>(c0)];
        const HexVertexId v1 = hex[static_cast<std::size_t>(c1)];
        const std::uint32_t id = idOf(v0, v1);
        const core::Vec3d d = layoutPositions[v1.index()] - layoutPositions[v0.index()];
        lengthSum[id] += std::sqrt(core::dot(d, d)) * scale;
        ++lengthCount[id];
      }
  }
  const std::size_t hexEdges = lengthSum.size();
  // Arc grid edges that no hex contains (a positive arc between collapsed blocks): their own
  // sheets, ℓ_arc / q_arc long.
  for (core::ArcId a : tm.arcs.ids()) {
    const long qa = q[a];
    if (qa <= 0) continue;
    const std::vector<HexVertexId> chain = coarse.arcChain(tm, a);
    const double step = core::toDouble(tm.arcs[a].length) / static_cast<double>(qa);
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
      const std::uint32_t id = idOf(chain[i], chain[i + 1]);
      if (id >= hexEdges && lengthCount[id] == 0) {
        lengthSum[id] = step;
        lengthCount[id] = 1;
      }
    }
  }

  UnionFind uf(lengthSum.size());
  for (HexId h : coarse.hexes.ids()) {
    const Hex& hex = coarse.hexes[h];
    for (std::size_t a = 0; a < 3; ++a) {
      std::array<std::uint32_t, 4> ids{};
      for (std::size_t k = 0; k < 4; ++k) {
        const auto& [c0, c1] = kAxisEdges[a][k];
        ids[k] = edgeId.at(
            edgeKey(hex[static_cast<std::size_t>(c0)], hex[static_cast<std::size_t>(c1)]));
        uf.unite(ids[0], ids[k]);
      }
      hexEdge[h][a] = ids[0];
    }
  }

  SheetDecomposition out;
  out.numEdges = lengthSum.size();
  std::vector<SheetId> sheetOfRoot(lengthSum.size());
  std::vector<SheetId> sheetOfEdge(lengthSum.size());
  core::IdVector<SheetId, double> sum;
  core::IdVector<SheetId, int> count;
  for (std::uint32_t e = 0; e < lengthSum.size(); ++e) {
    const std::uint32_t r = uf.find(e);
    if (!sheetOfRoot[r].isValid()) {
      sheetOfRoot[r] = sum.push_back(0);
      count.push_back(0);
    }
    const SheetId s = sheetOfRoot[r];
    sheetOfEdge[e] = s;
    // Objective Σ_e (n − λ ℓ_e)²: its minimiser is λ times the plain mean over the edges.
    sum[s] += lengthSum[e] / lengthCount[e];
    ++count[s];
  }
  out.numSheets = sum.size();
  out.length.resize(sum.size());
  out.edges.resize(sum.size());
  for (SheetId s : sum.ids()) {
    out.length[s] = sum[s] / count[s];
    out.edges[s] = static_cast<std::size_t>(count[s]);
  }
  for (const auto& [key, id] : edgeId) out.edgeSheet.emplace(key, sheetOfEdge[id]);
  out.hexSheet.resize(coarse.hexes.size());
  for (HexId h : coarse.hexes.ids())
    for (std::size_t a = 0; a < 3; ++a) out.hexSheet[h][a] = sheetOfEdge[hexEdge[h][a]];
  return out;
}

long long refinedHexCount(const SheetDecomposition& sheets, const SheetCountVector& n) {
  long long total = 0;
  for (const auto& hs : sheets.hexSheet)
    total += static_cast<long long>(n[hs[0]]) * n[hs[1]] * n[hs[2]];
  return total;
}

SheetCounts chooseSheetCounts(const SheetDecomposition& sheets, double targetHexes) {
  if (!(targetHexes > 0) || !std::isfinite(targetHexes))
    throw core::Error(core::ErrorCode::kInvalidArgument,
                      "the fine target must be a positive finite number");
  auto countsAt = [&](double scale) {
    SheetCountVector n(sheets.numSheets);
    for (SheetId s : n.ids()) n[s] = std::max(1L, std::lround(scale * sheets.length[s]));
    return n;
  };
  // The hex count as a double (no overflow while bracketing a large scale).
  auto hexesAt = [&](double scale) {
    const SheetCountVector n = countsAt(scale);
    double total = 0;
    for (const auto& hs : sheets.hexSheet)
      total += static_cast<double>(n[hs[0]]) * static_cast<double>(n[hs[1]]) *
               static_cast<double>(n[hs[2]]);
    return total;
  };
  SheetCounts best;
  double bestGap = std::abs(hexesAt(0) - targetHexes);
  best.scale = 0;
  auto consider = [&](double scale, double hexes) {
    const double gap = std::abs(hexes - targetHexes);
    if (gap < bestGap) {
      bestGap = gap;
      best.scale = scale;
    }
  };
  // Start at the scale whose unrounded count is the target, bracket, then bisect: the count
  // is a non-decreasing step function of the scale.
  double volume = 0;
  for (const auto& hs : sheets.hexSheet)
    volume += sheets.length[hs[0]] * sheets.length[hs[1]] * sheets.length[hs[2]];
  if (volume > 0 && hexesAt(0) < targetHexes) {
    double lo = 0, hi = std::cbrt(targetHexes / volume);
    for (int i = 0; i < 200 && hexesAt(hi) < targetHexes; ++i) {
      lo = hi;
      hi *= 2;
    }
    consider(hi, hexesAt(hi));
    for (int i = 0; i < 100 && hi - lo > 1e-12 * hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      const double h = hexesAt(mid);
      consider(mid, h);
      (h < targetHexes ? lo : hi) = mid;
    }
  }
  best.n = countsAt(best.scale);
  roundTowardsTarget(sheets, best.scale, targetHexes, best.n);
  best.hexes = refinedHexCount(sheets, best.n);
  return best;
}

}  // namespace flexhex::hex
