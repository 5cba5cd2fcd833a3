#include "flexhex/quant/multi_edge.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <string>

#include "flexhex/quant/bundle_search.hpp"
#include "flexhex/quant/detail/arc_path.hpp"

namespace flexhex::quant {
namespace {

/// Zero regions (sets of grid points that become one hex vertex or one hex-edge midpoint) of
/// the node points and of the midpoints of unit arcs: one search per region, kept for paths.
struct Regions {
  std::vector<std::unique_ptr<BundleSearch>> searches;
  core::IdVector<NodeId, std::int32_t> ofNode, stateOfNode;
  core::IdVector<ArcId, std::int32_t> ofMidpoint;
};

Regions findRegions(const tmesh::TMesh& tm, const IntegerGridGraph& g) {
  Regions r;
  r.ofNode.assign(tm.nodes.size(), -1);
  r.stateOfNode.assign(tm.nodes.size(), -1);
  r.ofMidpoint.assign(tm.arcs.size(), -1);
  const Quantization& q = g.q();
  auto explore = [&](ElementIndex start) {
    auto search = std::make_unique<BundleSearch>(g);
    search->addStart(start, g.interior(start));
    search->run([](ElementIndex) { return true; }, [](std::int32_t) { return true; });
    const auto id = static_cast<std::int32_t>(r.searches.size());
    for (std::size_t i = 0; i < search->numStates(); ++i) {
      const ElementIndex e = search->state(static_cast<std::int32_t>(i)).element;
      if (g.kind(e) == ElementKind::kNode) {
        const NodeId n = g.node(e);
        if (r.ofNode[n] < 0) {
          r.ofNode[n] = id;
          r.stateOfNode[n] = static_cast<std::int32_t>(i);
        }
      } else if (g.kind(e) == ElementKind::kArc && q[g.arc(e)] == 1) {
        r.ofMidpoint[g.arc(e)] = id;
      }
    }
    r.searches.push_back(std::move(search));
  };
  for (NodeId n : tm.nodes.ids())
    if (r.ofNode[n] < 0) explore(g.nodeElement(n));
  for (ArcId a : tm.arcs.ids())
    if (q[a] == 1 && r.ofMidpoint[a] < 0) explore(g.arcElement(a));
  return r;
}

/// Arcs of a path inside node n's zero region from the region's start to n.
std::vector<ArcId> pathInRegion(const tmesh::TMesh& tm, const IntegerGridGraph& g, const Regions& r,
                                NodeId n) {
  const BundleSearch& s = *r.searches[static_cast<std::size_t>(r.ofNode[n])];
  return arcPathOfSearchPath(tm, g, s, s.pathTo(r.stateOfNode[n]));
}

}  // namespace

std::vector<StructureViolation> findMultiEdgeViolations(const tmesh::TMesh& tm,
                                                        const IntegerGridGraph& g) {
  std::vector<StructureViolation> out;
  const Quantization& q = g.q();
  const Regions r = findRegions(tm, g);
  // Unit arcs by the unordered pair of end regions (a hex edge), then by midpoint region.
  std::map<std::pair<std::int32_t, std::int32_t>, std::map<std::int32_t, ArcId>> edges;
  auto violation = [&](const std::vector<ArcId>& arcs, const std::string& what) {
    StructureViolation v;
    v.kind = ConstraintKind::kMultiEdge;
    v.rhs = 3;
    v.arcPath = arcs;
    for (ArcId a : arcs)
      for (NodeId n : {tm.arcs[a].from, tm.arcs[a].to})
        for (ArcId b : pathInRegion(tm, g, r, n)) v.arcPath.push_back(b);
    v.zeroArcs = zeroArcsOn(v.arcPath, q, arcs);  // the loop's own arcs are 1 or 2 long
    v.description = what;
    out.push_back(std::move(v));
  };
  for (ArcId a : tm.arcs.ids()) {
    const std::int32_t x = r.ofNode[tm.arcs[a].from];
    const std::int32_t y = r.ofNode[tm.arcs[a].to];
    if (q[a] == 2 && x == y) {
      // Two hex edges v–w, w–v: a loop of two edges on one arc (its ends merged).
      violation({a}, "arc " + std::to_string(a.index()) +
                         " of length 2 is a loop of two hex edges (its ends are one hex vertex)");
      continue;
    }
    if (q[a] != 1) continue;
    if (x == y) {
      // A loop of one hex edge (its two ends merged through zero arcs): as short as a loop
      // can get; it too must reach 3.
      violation({a}, "arc " + std::to_string(a.index()) +
                         " is a hex edge whose two ends are one hex vertex");
      continue;
    }
    edges[{std::min(x, y), std::max(x, y)}].try_emplace(r.ofMidpoint[a], a);
  }
  for (const auto& [ends, byMidpoint] : edges) {
    if (byMidpoint.size() < 2) continue;
    const ArcId first = byMidpoint.begin()->second;
    for (auto it = std::next(byMidpoint.begin()); it != byMidpoint.end(); ++it) {
      const ArcId other = it->second;
      violation({first, other}, "arcs " + std::to_string(first.index()) + " and " +
                                    std::to_string(other.index()) +
                                    " are two hex edges between the same two hex vertices");
    }
  }
  return out;
}

}  // namespace flexhex::quant
