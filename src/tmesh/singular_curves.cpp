// Interior singular curves as chains of T-mesh arcs.
#include "flexhex/tmesh/singular_curves.hpp"

#include <cstdint>

namespace flexhex::tmesh {

bool isInteriorSingularArc(const Arc& arc) {
  return arc.isSingular() && !arc.onBoundary && !arc.isFeature();
}

std::vector<ArcCurve> interiorSingularCurves(const TMesh& tm) {
  std::vector<std::uint8_t> used(tm.arcs.size(), 0);
  auto curveArcsAt = [&](NodeId n) {
    std::vector<ArcId> out;
    for (ArcId a : tm.nodes[n].arcs)
      if (isInteriorSingularArc(tm.arcs[a])) out.push_back(a);
    return out;
  };
  // A node the curve runs through (rather than ends or branches at).
  auto passes = [&](NodeId n) {
    return !(tm.nodes[n].flags & kNodeSingular) && curveArcsAt(n).size() == 2;
  };
  auto other = [&](ArcId a, NodeId n) {
    return tm.arcs[a].from == n ? tm.arcs[a].to : tm.arcs[a].from;
  };
  // Extends the curve from its last node until it ends or closes.
  auto extend = [&](ArcCurve& c) {
    while (passes(c.nodes.back())) {
      ArcId next;
      for (ArcId a : curveArcsAt(c.nodes.back()))
        if (!used[a.index()]) next = a;
      if (!next.isValid()) {
        c.closed = c.nodes.back() == c.nodes.front();
        return;
      }
      used[next.index()] = 1;
      c.arcs.push_back(next);
      c.nodes.push_back(other(next, c.nodes.back()));
    }
  };

  std::vector<ArcCurve> curves;
  // Open curves first, started at an end (a node the curve does not pass through) …
  for (ArcId a : tm.arcs.ids()) {
    if (used[a.index()] || !isInteriorSingularArc(tm.arcs[a])) continue;
    for (NodeId start : {tm.arcs[a].from, tm.arcs[a].to}) {
      if (passes(start) || used[a.index()]) continue;
      ArcCurve c;
      c.nodes = {start};
      used[a.index()] = 1;
      c.arcs.push_back(a);
      c.nodes.push_back(other(a, start));
      extend(c);
      curves.push_back(std::move(c));
    }
  }
  // … then closed loops, which have no end.
  for (ArcId a : tm.arcs.ids()) {
    if (used[a.index()] || !isInteriorSingularArc(tm.arcs[a])) continue;
    ArcCurve c;
    c.nodes = {tm.arcs[a].from};
    used[a.index()] = 1;
    c.arcs.push_back(a);
    c.nodes.push_back(tm.arcs[a].to);
    extend(c);
    c.closed = true;
    curves.push_back(std::move(c));
  }
  return curves;
}

}  // namespace flexhex::tmesh
