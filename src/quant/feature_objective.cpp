#include "flexhex/quant/feature_objective.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>

#include "flexhex/quant/detail/feature_columns.hpp"

namespace flexhex::quant {
namespace {

using core::Direction;
using core::Rotation;
using core::Vec3d;
using tmesh::TMesh;

constexpr double kInf = std::numeric_limits<double>::infinity();

NodeId otherEnd(const tmesh::Arc& a, NodeId n) {
  return a.from == n ? a.to : a.from;
}

/// Dijkstra over the node–arc graph restricted to `allowed` arcs, from several sources.
struct ShortestPaths {
  core::IdVector<NodeId, double> dist;
  core::IdVector<NodeId, std::int32_t> source;  ///< index into the source list
  core::IdVector<NodeId, ArcId> viaArc;         ///< arc used to reach the node, invalid at sources
};

ShortestPaths dijkstra(const TMesh& tm, const ArcLengths& ell, const std::vector<NodeId>& sources,
                       const core::IdVector<ArcId, std::uint8_t>* allowed) {
  ShortestPaths sp{core::IdVector<NodeId, double>(tm.nodes.size(), kInf),
                   core::IdVector<NodeId, std::int32_t>(tm.nodes.size(), -1),
                   core::IdVector<NodeId, ArcId>(tm.nodes.size())};
  // Nodes ordered by (distance, id): ids compare as their indices.
  using Entry = std::pair<double, NodeId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    sp.dist[sources[i]] = 0;
    sp.source[sources[i]] = static_cast<std::int32_t>(i);
    queue.push({0, sources[i]});
  }
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > sp.dist[u]) continue;
    for (ArcId a : tm.nodes[u].arcs) {
      if (allowed != nullptr && !(*allowed)[a]) continue;
      const NodeId v = otherEnd(tm.arcs[a], u);
      const double nd = d + ell[a];
      if (nd < sp.dist[v]) {
        sp.dist[v] = nd;
        sp.source[v] = sp.source[u];
        sp.viaArc[v] = a;
        queue.push({nd, v});
      }
    }
  }
  return sp;
}

/// Greedy farthest-point pseudo seeds on one feature (given by its arcs) until it has
/// `wanted` seeds.
void addPseudoSeeds(const TMesh& tm, const ArcLengths& ell, const std::vector<ArcId>& arcs,
                    std::size_t wanted, core::IdVector<NodeId, std::uint8_t>& isSeed,
                    std::vector<NodeId>& seeds, std::size_t& added) {
  core::IdVector<ArcId, std::uint8_t> allowed(tm.arcs.size(), 0);
  std::set<NodeId> nodes;
  for (ArcId a : arcs) {
    allowed[a] = 1;
    nodes.insert(tm.arcs[a].from);
    nodes.insert(tm.arcs[a].to);
  }
  std::vector<NodeId> local;
  for (NodeId n : nodes)
    if (isSeed[n]) local.push_back(n);
  while (local.size() < wanted) {
    NodeId far;
    double best = -1;
    if (local.empty()) {
      far = *nodes.begin();
    } else {
      const ShortestPaths sp = dijkstra(tm, ell, local, &allowed);
      for (NodeId n : nodes)
        if (!isSeed[n] && sp.dist[n] < kInf && sp.dist[n] > best) {
          best = sp.dist[n];
          far = n;
        }
      if (!far.isValid() || best <= 0) break;
    }
    isSeed[far] = 1;
    seeds.push_back(far);
    local.push_back(far);
    ++added;
  }
}

/// Carries direction frames along a path from block to block around its nodes.
class FrameTransport {
 public:
  explicit FrameTransport(const TMesh& tm) : tm_(tm), patchesAt_(tm.nodes.size()) {
    for (PatchId p : tm.patches.ids())
      for (const auto& side : tm.patches[p].sides)
        for (const tmesh::SideArc& sa : side) {
          patchesAt_[tm.arcs[sa.arc].from].insert(p);
          patchesAt_[tm.arcs[sa.arc].to].insert(p);
        }
  }

  /// Signs per axis of arc a traversed from node n, with the frame (block, rotation into the
  /// path frame) updated to a block containing a: the nearest such block around n.
  std::optional<std::array<std::int8_t, 3>> step(ArcId a, NodeId n) {
    // Breadth-first over blocks around n, starting at the current block.
    std::map<BlockId, Rotation> frame{{block_, rotation_}};
    std::deque<BlockId> queue{block_};
    while (!queue.empty()) {
      const BlockId b = queue.front();
      queue.pop_front();
      const Rotation r = frame.at(b);
      for (const tmesh::BlockArc& ba : tm_.blocks[b].arcs) {
        if (ba.arc != a) continue;
        const tmesh::Block& block = tm_.blocks[b];
        const bool forward = block.nodes[ba.from].node == n;
        if (!forward && block.nodes[ba.to].node != n) continue;
        const Direction d = forward ? ba.direction : ba.direction.opposite();
        const Direction inFrame = r.apply(d);
        block_ = b;
        rotation_ = r;
        std::array<std::int8_t, 3> s{0, 0, 0};
        s[static_cast<std::size_t>(core::axisIndex(inFrame.axis()))] =
            static_cast<std::int8_t>(inFrame.sign());
        return s;
      }
      for (PatchId p : patchesAt_[n]) {
        const tmesh::Patch& patch = tm_.patches[p];
        if (patch.isBoundary()) continue;
        for (int side = 0; side < 2; ++side) {
          if (patch.blocks[side] != b) continue;
          const BlockId c = patch.blocks[1 - side];
          if (frame.contains(c)) continue;
          // transition: chart(blocks[0]) → chart(blocks[1]); directions of c into b's chart.
          const Rotation toB =
              side == 0 ? patch.transition.rotation().inverse() : patch.transition.rotation();
          frame.emplace(c, toB.then(r));
          queue.push_back(c);
        }
      }
    }
    return std::nullopt;
  }

  void start(ArcId a, NodeId n) {
    for (BlockId b : tm_.blocks.ids())
      for (const tmesh::BlockArc& ba : tm_.blocks[b].arcs)
        if (ba.arc == a &&
            (tm_.blocks[b].nodes[ba.from].node == n || tm_.blocks[b].nodes[ba.to].node == n)) {
          block_ = b;
          rotation_ = Rotation::identity();
          return;
        }
  }

 private:
  const TMesh& tm_;
  core::IdVector<NodeId, std::set<PatchId>> patchesAt_;
  BlockId block_;
  Rotation rotation_;
};

double triangleArea(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const Vec3d x = core::cross(b - a, c - a);
  return 0.5 * std::sqrt(core::dot(x, x));
}

/// Where each arc occurs in the blocks: (block, index into block.arcs), in block order and
/// block-arc order (the order dualArea sums in), so that dualArea does not scan every block
/// for every arc (quadratic in the arcs).
using ArcOccurrences = core::IdVector<ArcId, std::vector<std::pair<BlockId, std::uint32_t>>>;

ArcOccurrences arcOccurrences(const TMesh& tm) {
  ArcOccurrences out(tm.arcs.size());
  for (BlockId b : tm.blocks.ids()) {
    const tmesh::Block& block = tm.blocks[b];
    for (std::uint32_t i = 0; i < block.arcs.size(); ++i) out[block.arcs[i].arc].push_back({b, i});
  }
  return out;
}

/// Dual area of arc a (barycentric dual in the parameter space, summed over its blocks).
double dualArea(const TMesh& tm, const ArcOccurrences& occurrences, ArcId a, double scale) {
  double area = 0;
  const std::vector<core::PatchId>& arcPatches = tm.arcs[a].patches;
  for (const auto& [b, i] : occurrences[a]) {
    const tmesh::Block& block = tm.blocks[b];
    const tmesh::BlockArc& ba = block.arcs[i];
    const Vec3d mb = core::toDouble(block.boxMin + block.boxMax) * 0.5;
    const core::Vec3Q from = block.nodes[ba.from].position;
    const core::Vec3Q to = block.nodes[ba.to].position;
    const Vec3d ma = core::toDouble(from + to) * 0.5;
    const core::Vec3Q mid = (from + to) * core::Rational(1, 2);
    std::vector<Vec3d> patchMids;
    for (const tmesh::BlockPatch& bp : block.patches) {
      const tmesh::Patch& patch = tm.patches[bp.patch];
      if (!std::binary_search(arcPatches.begin(), arcPatches.end(), bp.patch)) continue;
      const core::Vec3Q& c = block.nodes[bp.corner].position;
      const core::Vec3Q s = bp.dirS.vector<core::Rational>(), t = bp.dirT.vector<core::Rational>();
      // The arc lies on this patch half if its midpoint is inside the rectangle.
      const core::Vec3Q rel = mid - c;
      const core::Rational ls = core::dot(rel, s), lt = core::dot(rel, t);
      const int k = core::axisIndex(bp.side.axis());
      if (rel[static_cast<std::size_t>(k)] != 0 || ls < 0 || lt < 0 || ls > patch.width ||
          lt > patch.height)
        continue;
      patchMids.push_back(core::toDouble(c + s * (patch.width / 2) + t * (patch.height / 2)));
    }
    if (patchMids.size() != 2) continue;
    area += triangleArea(ma, patchMids[0], mb) + triangleArea(ma, mb, patchMids[1]);
  }
  return area * scale * scale;
}

/// The Voronoi network's paths, then the thickness paths.
std::vector<std::reference_wrapper<const FeaturePath>> allPaths(const FeatureObjective& o) {
  std::vector<std::reference_wrapper<const FeaturePath>> all(o.paths.begin(), o.paths.end());
  all.insert(all.end(), o.thickness.begin(), o.thickness.end());
  return all;
}

}  // namespace

FeatureObjective buildFeatureObjective(const TMesh& tm, const ArcLengths& ell, double targetHexes) {
  FeatureObjective out;
  // λ must keep λ·d_arc a tie-breaker at every target. The path weights w_e = A_e / (3‖e_ℓ‖)
  // are lengths in grid units (area over length, ∝ V_ℓ^{1/3}), d_arc is unitless, so λ must be
  // a length too: the paper's 10⁻³ V_ℓ grows like V_ℓ^{2/3} relative to d_feature, and the
  // regulariser made up 57% of the objective at V_ℓ = 10³ and 99% at 10⁶ (issue #13).
  // 10⁻³ V_ℓ^{1/3} equals the paper's value at its coarsest setting V_ℓ = 1.
  out.lambda = 1e-3 * std::cbrt(targetHexes);
  double scale = 0;
  for (ArcId a : tm.arcs.ids()) {
    const double len = tm.arcs[a].length.get_d();
    if (len > 0) {
      scale = ell[a] / len;
      break;
    }
  }

  out.thickness = thicknessPaths(tm, ell, scale);

  // Seeds: feature nodes, then pseudo seeds on node-poor features.
  core::IdVector<NodeId, std::uint8_t> isSeed(tm.nodes.size(), 0);
  std::vector<NodeId> seeds;
  for (NodeId n : tm.nodes.ids())
    if (tm.nodes[n].flags & tmesh::kNodeFeature) {
      isSeed[n] = 1;
      seeds.push_back(n);
    }
  std::map<std::uint32_t, std::vector<ArcId>> curves, surfaces;
  for (ArcId a : tm.arcs.ids())
    if (tm.arcs[a].isFeature()) curves[tm.arcs[a].featureCurve.index()].push_back(a);
  for (PatchId p : tm.patches.ids()) {
    const tmesh::Patch& patch = tm.patches[p];
    if (!patch.featureSurface.isValid()) continue;
    for (const auto& side : patch.sides)
      for (const tmesh::SideArc& sa : side)
        surfaces[patch.featureSurface.index()].push_back(sa.arc);
  }
  for (const auto& [c, arcs] : curves)
    addPseudoSeeds(tm, ell, arcs, 3, isSeed, seeds, out.pseudoSeeds);
  for (auto& [s, arcs] : surfaces) {
    std::sort(arcs.begin(), arcs.end());
    arcs.erase(std::unique(arcs.begin(), arcs.end()), arcs.end());
    addPseudoSeeds(tm, ell, arcs, 5, isSeed, seeds, out.pseudoSeeds);
  }
  out.seeds = seeds.size();
  if (seeds.size() < 2) return out;

  // Voronoi colouring, interface arcs and interfaces (union-find through common patches).
  const ShortestPaths sp = dijkstra(tm, ell, seeds, nullptr);
  std::vector<std::uint32_t> parent(tm.arcs.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto colours = [&](ArcId a) {
    const std::int32_t ca = sp.source[tm.arcs[a].from], cb = sp.source[tm.arcs[a].to];
    return std::pair(std::min(ca, cb), std::max(ca, cb));
  };
  auto isInterface = [&](ArcId a) {
    const auto [ca, cb] = colours(a);
    return ca >= 0 && ca != cb;
  };
  for (const tmesh::Patch& patch : tm.patches) {
    ArcId first;
    std::vector<ArcId> arcs;
    for (const auto& side : patch.sides)
      for (const tmesh::SideArc& sa : side)
        if (isInterface(sa.arc)) arcs.push_back(sa.arc);
    for (std::size_t i = 0; i < arcs.size(); ++i)
      for (std::size_t j = i + 1; j < arcs.size(); ++j)
        if (colours(arcs[i]) == colours(arcs[j]))
          parent[find(arcs[i].index())] = find(arcs[j].index());
  }
  std::map<std::uint32_t, std::vector<ArcId>> interfaces;
  for (ArcId a : tm.arcs.ids())
    if (isInterface(a)) interfaces[find(a.index())].push_back(a);
  out.interfaces = interfaces.size();

  FrameTransport transport(tm);
  const ArcOccurrences occurrences = arcOccurrences(tm);
  auto treePath = [&](NodeId n) {  // arcs from the seed of n down to n
    std::vector<ArcId> arcs;
    for (NodeId v = n; sp.viaArc[v].isValid();) {
      const ArcId a = sp.viaArc[v];
      arcs.push_back(a);
      v = otherEnd(tm.arcs[a], v);
    }
    std::reverse(arcs.begin(), arcs.end());
    return arcs;
  };
  for (const auto& [root, arcs] : interfaces) {
    // Shortest seed-to-seed path through the interface.
    ArcId best;
    double bestCost = kInf;
    for (ArcId a : arcs) {
      const double cost = sp.dist[tm.arcs[a].from] + ell[a] + sp.dist[tm.arcs[a].to];
      if (cost < bestCost) {
        bestCost = cost;
        best = a;
      }
    }
    const tmesh::Arc& mid = tm.arcs[best];
    std::vector<ArcId> path = treePath(mid.from);
    path.push_back(best);
    std::vector<ArcId> back = treePath(mid.to);
    path.insert(path.end(), back.rbegin(), back.rend());
    const NodeId start = seeds[static_cast<std::size_t>(sp.source[mid.from])];
    FeaturePath fp;
    fp.from = start;
    fp.to = seeds[static_cast<std::size_t>(sp.source[mid.to])];
    NodeId at = start;
    transport.start(path.front(), at);
    bool ok = true;
    for (ArcId a : path) {
      const std::optional<std::array<std::int8_t, 3>> s = transport.step(a, at);
      if (!s) {
        ok = false;
        break;
      }
      fp.arcs.push_back({a, *s});
      at = otherEnd(tm.arcs[a], at);
    }
    if (!ok || fp.arcs.empty()) continue;
    double length2 = 0;
    for (int axis = 0; axis < 3; ++axis) {
      double sum = 0;
      for (const auto& [a, s] : fp.arcs) sum += s[static_cast<std::size_t>(axis)] * ell[a];
      length2 += sum * sum;
    }
    if (length2 <= 0) continue;
    double area = 0;
    for (ArcId a : arcs) area += dualArea(tm, occurrences, a, scale);
    fp.weight = area / (3 * std::sqrt(length2));
    if (fp.weight > 0) out.paths.push_back(std::move(fp));
  }
  return out;
}

std::vector<solve::SquaredForm> featureForms(const FeatureObjective& objective,
                                             const ArcLengths& ell) {
  std::vector<solve::SquaredForm> forms;
  for (const FeaturePath& p : allPaths(objective)) {
    for (int axis = 0; axis < 3; ++axis) {
      solve::SquaredForm f;
      f.weight = p.weight;
      f.target = 0;
      for (const auto& [a, s] : p.arcs) {
        const int sign = s[static_cast<std::size_t>(axis)];
        if (sign == 0) continue;
        f.terms.push_back({a.index(), sign});
        f.target += sign * ell[a];
      }
      if (!f.terms.empty()) forms.push_back(std::move(f));
    }
  }
  if (objective.lambda > 0)
    for (ArcId a : ell.ids()) forms.push_back({{{a.index(), 1}}, ell[a], objective.lambda});
  return forms;
}

double featureDistortion(const FeatureObjective& objective, const ArcLengths& ell,
                         const Quantization& q) {
  double d = 0;
  for (const FeaturePath& p : allPaths(objective)) {
    for (int axis = 0; axis < 3; ++axis) {
      double sum = 0;
      for (const auto& [a, s] : p.arcs)
        sum += s[static_cast<std::size_t>(axis)] * (static_cast<double>(q[a]) - ell[a]);
      d += p.weight * sum * sum;
    }
  }
  return d;
}

double arcDistortion(const ArcLengths& ell, const Quantization& q) {
  double d = 0;
  for (ArcId a : q.ids()) {
    const double e = static_cast<double>(q[a]) - ell[a];
    d += e * e;
  }
  return d;
}

}  // namespace flexhex::quant
