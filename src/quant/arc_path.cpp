#include "flexhex/quant/detail/arc_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "flexhex/core/error.hpp"

namespace flexhex::quant {
namespace {

struct SideNode {
  NodeId node;
  long s, t;              ///< local grid coordinates (graph resolution)
  core::Rational ls, lt;  ///< seamless local coordinates
};

/// Nodes on the boundary of a patch with their local coordinates.
std::vector<SideNode> patchBoundaryNodes(const tmesh::TMesh& tm, const IntegerGridGraph& graph,
                                         PatchId p) {
  const tmesh::Patch& patch = tm.patches[p];
  const long R = graph.resolution();
  const auto [w, h] = graph.patchSize(p);
  std::vector<SideNode> out;
  // Side k starts at: 0 → (0,0), 1 → (W,0), 2 → (0,H), 3 → (0,0); runs along S (0, 2) or T.
  for (int side = 0; side < 4; ++side) {
    long s = side == 1 ? R * w : 0, t = side == 2 ? R * h : 0;
    core::Rational ls = side == 1 ? patch.width : core::Rational(0);
    core::Rational lt = side == 2 ? patch.height : core::Rational(0);
    const bool alongS = side == 0 || side == 2;
    for (const tmesh::SideArc& sa : patch.sides[side]) {
      const tmesh::Arc& arc = tm.arcs[sa.arc];
      out.push_back({sa.forward ? arc.from : arc.to, s, t, ls, lt});
      const long step = R * graph.q()[sa.arc];
      if (alongS) {
        s += step;
        ls += arc.length;
      } else {
        t += step;
        lt += arc.length;
      }
      out.push_back({sa.forward ? arc.to : arc.from, s, t, ls, lt});
    }
  }
  return out;
}

double centre(const LocalBox& b, int k) {
  return 0.5 * static_cast<double>(b.lo[k] + b.hi[k]);
}

}  // namespace

NodeId nearestNode(const tmesh::TMesh& tm, const IntegerGridGraph& graph, ElementIndex e,
                   const LocalBox& box) {
  switch (graph.kind(e)) {
    case ElementKind::kNode:
      return graph.node(e);
    case ElementKind::kArc: {
      const ArcId a = graph.arc(e);
      const double half = 0.5 * static_cast<double>(graph.resolution() * graph.q()[a]);
      return centre(box, 0) <= half ? tm.arcs[a].from : tm.arcs[a].to;
    }
    case ElementKind::kPatch: {
      NodeId best;
      double bestD = std::numeric_limits<double>::infinity();
      for (const SideNode& sn : patchBoundaryNodes(tm, graph, graph.patch(e))) {
        const double d = std::abs(static_cast<double>(sn.s) - centre(box, 0)) +
                         std::abs(static_cast<double>(sn.t) - centre(box, 1));
        if (d < bestD || (d == bestD && sn.node < best)) {
          bestD = d;
          best = sn.node;
        }
      }
      return best;
    }
  }
  return NodeId::invalid();
}

std::uint32_t nodeOnIncidence(const tmesh::TMesh& tm, const IntegerGridGraph& graph,
                              std::uint32_t i, NodeId n) {
  const Incidence& inc = graph.incidence(i);
  const tmesh::Block& block = tm.blocks[inc.block];
  switch (graph.kind(inc.element)) {
    case ElementKind::kNode:
      return inc.local;
    case ElementKind::kArc: {
      const tmesh::BlockArc& ba = block.arcs[inc.local];
      return block.nodes[ba.from].node == n ? ba.from : ba.to;
    }
    case ElementKind::kPatch: {
      const tmesh::BlockPatch& bp = block.patches[inc.local];
      for (const SideNode& sn : patchBoundaryNodes(tm, graph, bp.patch)) {
        if (sn.node != n) continue;
        const core::Vec3Q pos = block.nodes[bp.corner].position +
                                bp.dirS.vector<core::Rational>() * sn.ls +
                                bp.dirT.vector<core::Rational>() * sn.lt;
        for (std::uint32_t k = 0; k < block.nodes.size(); ++k)
          if (block.nodes[k].node == n && block.nodes[k].position == pos) return k;
      }
      break;
    }
  }
  throw core::Error(core::ErrorCode::kInternal, "node not found on the element incidence");
}

std::optional<std::vector<ArcId>> shortestArcPathInBlockAvoiding(const tmesh::TMesh& tm,
                                                                 const tmesh::Block& block,
                                                                 std::uint32_t fromNode,
                                                                 std::uint32_t toNode,
                                                                 std::optional<core::Axis> avoid) {
  if (fromNode == toNode) return std::vector<ArcId>{};
  const std::size_t n = block.nodes.size();
  std::vector<std::vector<std::uint32_t>> adjacent(n);
  for (std::uint32_t k = 0; k < block.arcs.size(); ++k) {
    if (avoid && block.arcs[k].direction.axis() == *avoid) continue;
    adjacent[block.arcs[k].from].push_back(k);
    adjacent[block.arcs[k].to].push_back(k);
  }
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::int64_t> via(n, -1);
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  dist[fromNode] = 0;
  queue.push({0, fromNode});
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    if (u == toNode) break;
    for (std::uint32_t k : adjacent[u]) {
      const tmesh::BlockArc& ba = block.arcs[k];
      const std::uint32_t v = ba.from == u ? ba.to : ba.from;
      const double nd = d + tm.arcs[ba.arc].length.get_d();
      if (nd < dist[v]) {
        dist[v] = nd;
        via[v] = k;
        queue.push({nd, v});
      }
    }
  }
  if (via[toNode] < 0) return std::nullopt;
  std::vector<ArcId> path;
  for (std::uint32_t v = toNode; v != fromNode;) {
    const tmesh::BlockArc& ba = block.arcs[static_cast<std::size_t>(via[v])];
    path.push_back(ba.arc);
    v = ba.from == v ? ba.to : ba.from;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<ArcId> shortestArcPathInBlock(const tmesh::TMesh& tm, BlockId b, std::uint32_t fromNode,
                                          std::uint32_t toNode) {
  std::optional<std::vector<ArcId>> path =
      shortestArcPathInBlockAvoiding(tm, tm.blocks[b], fromNode, toNode, std::nullopt);
  if (!path) throw core::Error(core::ErrorCode::kInternal, "no arc path inside a block");
  return std::move(*path);
}

std::vector<LinkStep> linkStepsOf(const BundleSearch& search,
                                  const std::vector<std::int32_t>& states) {
  std::vector<LinkStep> steps;
  for (std::size_t m = 1; m < states.size(); ++m) {
    const SearchState& prev = search.state(states[m - 1]);
    const SearchState& s = search.state(states[m]);
    // The anchor of a state is taken from the part of its box the next link carries on.
    const LocalBox& prevBox = s.fromBox;
    const LocalBox& box = m + 1 < states.size() ? search.state(states[m + 1]).fromBox : s.box;
    steps.push_back({s.fromIncidence, s.toIncidence, prev.element, s.element, prevBox, box});
  }
  return steps;
}

std::vector<ArcId> arcPathOfLinkSteps(const tmesh::TMesh& tm, const IntegerGridGraph& graph,
                                      const std::vector<LinkStep>& steps) {
  std::vector<ArcId> arcs;
  if (steps.empty()) return arcs;
  // anchors[m] is the node shared by the end of step m−1 and the start of step m.
  std::vector<NodeId> anchors(steps.size() + 1);
  anchors[0] = nearestNode(tm, graph, steps[0].fromElement, steps[0].fromBox);
  for (std::size_t m = 0; m < steps.size(); ++m)
    anchors[m + 1] = nearestNode(tm, graph, steps[m].toElement, steps[m].toBox);
  for (std::size_t m = 0; m < steps.size(); ++m) {
    const LinkStep& step = steps[m];
    const BlockId b = graph.incidence(step.toIncidence).block;
    const std::uint32_t from = nodeOnIncidence(tm, graph, step.fromIncidence, anchors[m]);
    const std::uint32_t to = nodeOnIncidence(tm, graph, step.toIncidence, anchors[m + 1]);
    const std::vector<ArcId> piece = shortestArcPathInBlock(tm, b, from, to);
    arcs.insert(arcs.end(), piece.begin(), piece.end());
  }
  return arcs;
}

std::vector<ArcId> arcPathOfSearchPath(const tmesh::TMesh& tm, const IntegerGridGraph& graph,
                                       const BundleSearch& search,
                                       const std::vector<std::int32_t>& states) {
  return arcPathOfLinkSteps(tm, graph, linkStepsOf(search, states));
}

std::vector<ArcId> zeroArcsOn(const std::vector<ArcId>& path, const Quantization& q,
                              const std::vector<ArcId>& also) {
  std::vector<ArcId> out = also;
  for (ArcId a : path)
    if (q[a] == 0) out.push_back(a);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace flexhex::quant
