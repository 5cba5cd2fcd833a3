// Greedy reduction of traced walls: merge two blocks whose union is a box (see reduce.hpp).
#include "reduce.hpp"

#include <algorithm>
#include <array>
#include <map>

#include "flexhex/core/error.hpp"

namespace flexhex::trace::detail {

namespace {

struct BlockPair {
  core::Transition toFirst;  ///< second block's chart → first block's chart
  bool consistent = true;
  bool blocked = false;
  std::vector<FaceKey> faces;
  Rational area = 0;  ///< parametric area of the faces, in the first block's chart
};

}  // namespace

std::size_t mergeBoxPairs(RefinableMesh& mesh, const BlockCharting& ch) {
  const std::size_t nb = ch.blocks;
  std::vector<Vec3Q> lo(nb), hi(nb);
  std::vector<std::uint8_t> seen(nb, 0);
  // A block's box from its wall faces only: every face bounding a block is a wall (the boundary
  // is one from the start), and a coordinate's extremes over the block's tets lie on its
  // boundary, so this is the box the tets span at O(walls) instead of O(tets) per round.
  const auto extend = [&](Index t, const std::array<Index, 3>& corners) {
    const Index b = ch.blockOf[t];
    for (Index v : corners) {
      const Vec3Q q = ch.apply(t, mesh.param(t, v));
      for (std::size_t k = 0; k < 3; ++k) {
        if (!seen[b] || q[k] < lo[b][k]) lo[b][k] = q[k];
        if (!seen[b] || q[k] > hi[b][k]) hi[b][k] = q[k];
      }
      seen[b] = 1;
    }
  };

  std::map<std::pair<Index, Index>, BlockPair> pairs;
  for (const auto& [key, attr] : mesh.faces()) {
    if (!attr.wall) continue;
    const auto& v = key.v;
    Index t = mesh.tetAcross(v[0], v[1], v[2], kNone);
    Index u = t == kNone ? kNone : mesh.tetAcross(v[0], v[1], v[2], t);
    if (t != kNone) extend(t, v);
    if (u != kNone) extend(u, v);
    if (u == kNone) continue;  // boundary (or an attribute of a face split away)
    if (ch.blockOf[t] > ch.blockOf[u]) std::swap(t, u);
    const Index a = ch.blockOf[t], b = ch.blockOf[u];
    if (a == b) continue;  // a self-adjacent block keeps its wall
    core::Transition toFirst = ch.toBlockOf(u)
                                   .inverse()
                                   .then(mesh.transition(mesh.chart(u), mesh.chart(t)))
                                   .then(ch.toBlockOf(t));
    auto [it, inserted] = pairs.try_emplace({a, b});
    BlockPair& pair = it->second;
    if (inserted) {
      pair.toFirst = std::move(toFirst);
    } else if (pair.toFirst != toFirst) {
      pair.consistent = false;
    }
    if (attr.explicitFeature) pair.blocked = true;
    for (int i = 0; i < 3; ++i)
      if (mesh.edgeFlags(v[i], v[(i + 1) % 3]) & kEdgeBlocking) pair.blocked = true;
    // The face is axis-planar: its area is the one non-zero component of the cross product.
    const Vec3Q p0 = ch.apply(t, mesh.param(t, v[0]));
    const Vec3Q n = core::cross(Vec3Q(ch.apply(t, mesh.param(t, v[1])) - p0),
                                Vec3Q(ch.apply(t, mesh.param(t, v[2])) - p0));
    for (std::size_t k = 0; k < 3; ++k) pair.area += abs(n[k]) / 2;
    pair.faces.push_back(key);
  }

  core::require(std::all_of(seen.begin(), seen.end(), [](std::uint8_t x) { return x != 0; }),
                "trace: a block without wall faces");
  std::vector<std::uint8_t> used(nb, 0);
  std::size_t merges = 0;
  for (const auto& [blocks, pair] : pairs) {
    const auto [a, b] = blocks;
    if (used[a] || used[b] || !pair.consistent || pair.blocked) continue;
    // b's box in a's chart.
    const Vec3Q c0 = pair.toFirst.apply(lo[b]), c1 = pair.toFirst.apply(hi[b]);
    int equalAxes = 0, touchingAxis = -1;
    Rational side = 1;
    for (std::size_t k = 0; k < 3; ++k) {
      const Rational& l = std::min(c0[k], c1[k]);
      const Rational& h = std::max(c0[k], c1[k]);
      if (l == lo[a][k] && h == hi[a][k]) {
        ++equalAxes;
        side *= h - l;
      } else if (h == lo[a][k] || l == hi[a][k]) {
        touchingAxis = static_cast<int>(k);
      }
    }
    if (equalAxes != 2 || touchingAxis < 0 || pair.area != side) continue;
    for (const FaceKey& f : pair.faces) mesh.faceAttr(f.v[0], f.v[1], f.v[2])->wall = false;
    used[a] = used[b] = 1;
    ++merges;
  }
  return merges;
}

}  // namespace flexhex::trace::detail
