#include "flexhex/quant/detail/feature_columns.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

namespace flexhex::quant {
namespace {

using core::Direction;
using core::Rational;
using core::Vec3Q;
using tmesh::TMesh;

bool endsWalk(const tmesh::Patch& p) {
  return p.isBoundary() || p.featureSurface.isValid();
}

/// The patch half of block b on its side `side` whose rectangle contains x (block chart).
std::optional<std::uint32_t> patchAt(const TMesh& tm, const tmesh::Block& block, Direction side,
                                     const Vec3Q& x) {
  for (std::uint32_t i : block.boxSides[side.index()]) {
    const tmesh::BlockPatch& bp = block.patches[i];
    const tmesh::Patch& patch = tm.patches[bp.patch];
    const Vec3Q rel = x - block.nodes[bp.corner].position;
    const Rational ls = core::dot(rel, bp.dirS.vector<Rational>());
    const Rational lt = core::dot(rel, bp.dirT.vector<Rational>());
    if (ls >= 0 && lt >= 0 && ls <= patch.width && lt <= patch.height) return i;
  }
  return std::nullopt;
}

/// Arcs of the blocks crossed from the centre of patch half `start` of block b inward, up to
/// the next feature surface; empty if the walk fails (no patch hit, a block met twice).
std::vector<ArcId> walk(const TMesh& tm, BlockId b, std::uint32_t start) {
  const tmesh::BlockPatch& sp = tm.blocks[b].patches[start];
  const tmesh::Patch& first = tm.patches[sp.patch];
  Vec3Q x = tm.blocks[b].nodes[sp.corner].position +
            sp.dirS.vector<Rational>() * (first.width / 2) +
            sp.dirT.vector<Rational>() * (first.height / 2);
  Direction v = sp.side.opposite();
  std::set<BlockId> seen;
  std::vector<ArcId> arcs;
  while (seen.insert(b).second) {
    const tmesh::Block& block = tm.blocks[b];
    const auto k = static_cast<std::size_t>(core::axisIndex(v.axis()));
    x[k] = v.isPositive() ? block.boxMax[k] : block.boxMin[k];
    for (std::uint32_t i : block.boxEdges[4 * k]) arcs.push_back(block.arcs[i].arc);
    const std::optional<std::uint32_t> exit = patchAt(tm, block, v, x);
    if (!exit) return {};
    const tmesh::BlockPatch& bp = block.patches[*exit];
    const tmesh::Patch& patch = tm.patches[bp.patch];
    if (endsWalk(patch)) return arcs;
    const core::Transition t = bp.half == 0 ? patch.transition : patch.transition.inverse();
    x = t.apply(x);
    v = t.rotation().apply(v);
    b = patch.blocks[1 - bp.half];
  }
  return {};
}

}  // namespace

std::vector<FeaturePath> thicknessPaths(const TMesh& tm, const ArcLengths& ell, double scale) {
  std::map<std::vector<ArcId>, double> weights;  // by arc chain: deterministic order
  for (BlockId b : tm.blocks.ids()) {
    const tmesh::Block& block = tm.blocks[b];
    for (std::uint32_t i = 0; i < block.patches.size(); ++i) {
      const tmesh::Patch& patch = tm.patches[block.patches[i].patch];
      if (!endsWalk(patch)) continue;
      std::vector<ArcId> arcs = walk(tm, b, i);
      double length = 0;
      for (ArcId a : arcs) length += ell[a];
      if (arcs.empty() || length <= 0) continue;
      std::sort(arcs.begin(), arcs.end());  // one key for a column walked from either end
      const double area = Rational(patch.width * patch.height).get_d() * scale * scale;
      weights[std::move(arcs)] += area / (2 * length);
    }
  }
  std::vector<FeaturePath> out;
  for (const auto& [arcs, weight] : weights) {
    if (weight <= 0) continue;
    FeaturePath p;
    p.weight = weight;
    for (ArcId a : arcs) p.arcs.push_back({a, {1, 0, 0}});
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace flexhex::quant
