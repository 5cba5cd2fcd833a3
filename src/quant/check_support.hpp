#pragma once
/// Helpers shared by the structure checks: per-element tables, and for the checks that judge a
/// merged grid point by the object's angles there (vertex rule, dihedral rule). Internal to quant/.

#include <algorithm>
#include <array>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "flexhex/quant/bundle_search.hpp"
#include "flexhex/quant/detail/arc_path.hpp"
#include "flexhex/quant/object_angles.hpp"
#include "flexhex/quant/structure_check.hpp"

namespace flexhex::quant::detail {

/// Fills v's arc path from a search path and its zero arcs (sorted, unique).
inline void finishViolation(StructureViolation& v, const tmesh::TMesh& tm,
                            const IntegerGridGraph& g, const BundleSearch& search,
                            const std::vector<std::int32_t>& path) {
  v.arcPath = arcPathOfSearchPath(tm, g, search, path);
  v.zeroArcs = zeroArcsOn(v.arcPath, g.q());
}

/// Element e's entry in the table of its kind (one table per node, arc and patch).
template <class T>
T ofElement(const IntegerGridGraph& g, ElementIndex e, const core::IdVector<NodeId, T>& perNode,
            const core::IdVector<ArcId, T>& perArc, const core::IdVector<PatchId, T>& perPatch) {
  switch (g.kind(e)) {
    case ElementKind::kNode:
      return perNode[g.node(e)];
    case ElementKind::kArc:
      return perArc[g.arc(e)];
    case ElementKind::kPatch:
      return perPatch[g.patch(e)];
  }
  return T();
}

/// Solid angle of the object at an interior point of element e (node, arc or patch).
inline double elementSolidAngle(const IntegerGridGraph& g, const ObjectAngles& angles,
                                ElementIndex e) {
  return ofElement(g, e, angles.node, angles.arc, angles.patch);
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

/// Grid points already judged as part of a merged point (element, local coordinates).
using SettledPoints = std::set<std::pair<ElementIndex, std::array<long, 2>>>;

/// Marks every point `search` settled and returns the state with the smallest valueOf(element)
/// and that value: the most constrained of the merged points.
template <class ValueOf>
std::pair<std::int32_t, double> settleAndFindTightest(const BundleSearch& search,
                                                      SettledPoints& settled, ValueOf valueOf) {
  double best = 1e300;
  std::int32_t tightest = 0;
  for (std::size_t k = 0; k < search.numStates(); ++k) {
    const SearchState& s = search.state(static_cast<std::int32_t>(k));
    settled.insert({s.element, s.box.lo});
    const double v = valueOf(s.element);
    if (v < best) {
      best = v;
      tightest = static_cast<std::int32_t>(k);
    }
  }
  return {tightest, best};
}

/// The distinct (block, block coordinates) at which the points settled by `search` lie.
using BlockPositions = std::set<std::pair<std::uint32_t, std::array<long, 3>>>;
inline BlockPositions blockPositions(const IntegerGridGraph& g, const BundleSearch& search) {
  BlockPositions positions;
  for (std::size_t k = 0; k < search.numStates(); ++k) {
    const SearchState& s = search.state(static_cast<std::int32_t>(k));
    for (std::uint32_t i : g.incidencesOf(s.element)) {
      const Box3 p = g.incidence(i).placement.toBlock(s.box);
      positions.insert({g.incidence(i).block.index(), {p.lo[0], p.lo[1], p.lo[2]}});
    }
  }
  return positions;
}

/// The remedy of the angle rules: re-root a search at the most constrained merged point
/// `root` (value `rootValue`) and constrain the link paths from it to the points whose value
/// exceeds rootValue + tolerance — or, if none does, to every other element.
template <class ValueOf>
void separateFromRoot(const tmesh::TMesh& tm, const IntegerGridGraph& g, const SearchState& root,
                      double rootValue, ValueOf valueOf, double tolerance,
                      const std::string& description, std::vector<StructureViolation>& out) {
  BundleSearch rooted(g);
  rooted.addStart(root.element, root.box);
  rooted.run([](ElementIndex) { return true; }, [](std::int32_t) { return true; });
  bool anyLarger = false;
  for (std::size_t k = 1; k < rooted.numStates(); ++k)
    anyLarger = anyLarger ||
                valueOf(rooted.state(static_cast<std::int32_t>(k)).element) > rootValue + tolerance;
  for (std::size_t k = 1; k < rooted.numStates(); ++k) {
    const SearchState& s = rooted.state(static_cast<std::int32_t>(k));
    if (s.element == root.element) continue;
    if (anyLarger && valueOf(s.element) <= rootValue + tolerance) continue;
    StructureViolation v;
    v.kind = ConstraintKind::kSingularIndex;
    v.description = description;
    finishViolation(v, tm, g, rooted, rooted.pathTo(static_cast<std::int32_t>(k)));
    if (!v.zeroArcs.empty()) out.push_back(std::move(v));
  }
}

}  // namespace flexhex::quant::detail
