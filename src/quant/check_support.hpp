#pragma once
/// Helpers shared by the structure checks that judge a merged grid point by the object's
/// angles there (vertex rule, dihedral rule). Internal to quant/.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "flexhex/quant/arc_path.hpp"
#include "flexhex/quant/bundle_search.hpp"
#include "flexhex/quant/object_angles.hpp"
#include "flexhex/quant/structure_check.hpp"

namespace flexhex::quant::detail {

/// Fills v's arc path from a search path and its zero arcs (sorted, unique).
inline void finishViolation(StructureViolation& v, const tmesh::TMesh& tm,
                            const IntegerGridGraph& g, const BundleSearch& search,
                            const std::vector<std::int32_t>& path) {
  v.arcPath = arcPathOfSearchPath(tm, g, search, path);
  for (ArcId a : v.arcPath)
    if (g.q()[a.index()] == 0) v.zeroArcs.push_back(a);
  std::sort(v.zeroArcs.begin(), v.zeroArcs.end());
  v.zeroArcs.erase(std::unique(v.zeroArcs.begin(), v.zeroArcs.end()), v.zeroArcs.end());
}

/// Solid angle of the object at an interior point of element e (node, arc or patch).
inline double elementSolidAngle(const IntegerGridGraph& g, const ObjectAngles& angles,
                                ElementIndex e) {
  switch (g.kind(e)) {
    case ElementKind::kNode:
      return angles.node[g.node(e).index()];
    case ElementKind::kArc:
      return angles.arc[g.arc(e).index()];
    case ElementKind::kPatch:
      return angles.patch[g.patch(e).index()];
  }
  return 0;
}

/// Whether a link touches some point of `point` (only such points can merge with others).
inline bool isLinked(const IntegerGridGraph& g, ElementIndex e, const LocalBox& point) {
  for (std::uint32_t i : g.incidencesOf(e)) {
    const Box3 p = g.incidence(i).placement.toBlock(point);
    for (const Link& l : g.links(i))
      if (!intersect(p, l.overlap).isEmpty()) return true;
  }
  return false;
}

}  // namespace flexhex::quant::detail
