#include "flexhex/tmesh/tmesh_summary.hpp"

#include <algorithm>
#include <vector>

namespace flexhex::tmesh {

TMeshSummary summarize(const TMesh& tm, double scale, double slimThreshold) {
  TMeshSummary s;
  s.nodes = tm.nodes.size();
  s.arcs = tm.arcs.size();
  s.patches = tm.patches.size();
  s.blocks = tm.blocks.size();
  s.toroidalBlocks = tm.diagnostics.toroidalBlocks.size();
  s.selfAdjacentBlocks = tm.diagnostics.selfAdjacentBlocks.size();
  s.closedArcsSplit = tm.diagnostics.closedArcsSplit;
  std::vector<double> lengths;
  lengths.reserve(tm.arcs.size());
  for (const Arc& a : tm.arcs) {
    if (a.isSingular()) ++s.singularArcs[a.singularIndex];
    if (a.isFeature()) ++s.featureArcs;
    const double l = a.length.get_d() * scale;
    lengths.push_back(l);
    if (l < slimThreshold) ++s.slimArcs;
  }
  for (const Patch& p : tm.patches) {
    if (p.featureSurface.isValid()) ++s.featurePatches;
    if (p.isBoundary()) ++s.boundaryPatches;
  }
  for (const Node& n : tm.nodes) {
    if (n.flags & kNodeFeature) ++s.featureNodes;
    if (n.flags & kNodeSingular) ++s.singularNodes;
    if (n.flags & kNodeTJunction) ++s.tJunctionNodes;
  }
  if (!lengths.empty()) {
    std::sort(lengths.begin(), lengths.end());
    s.minLength = lengths.front();
    s.maxLength = lengths.back();
    const std::size_t n = lengths.size();
    s.medianLength = n % 2 ? lengths[n / 2] : 0.5 * (lengths[n / 2 - 1] + lengths[n / 2]);
  }
  return s;
}

}  // namespace flexhex::tmesh
