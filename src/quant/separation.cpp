#include <algorithm>
#include <string>

#include "check_support.hpp"
#include "flexhex/quant/detail/arc_path.hpp"
#include "flexhex/quant/structure_check.hpp"

namespace flexhex::quant {
namespace {

std::int32_t ownerOf(const CriticalEntities& ce, const IntegerGridGraph& g, ElementIndex e) {
  return detail::ofElement(g, e, ce.ownerOfNode, ce.ownerOfArc, ce.ownerOfPatch);
}

void addEntityStarts(BundleSearch& search, const IntegerGridGraph& g, const CriticalEntity& ent) {
  for (NodeId n : ent.nodes) search.addStart(g.nodeElement(n), g.interior(g.nodeElement(n)));
  for (ArcId a : ent.arcs) search.addStart(g.arcElement(a), g.interior(g.arcElement(a)));
  for (PatchId p : ent.patches) search.addStart(g.patchElement(p), g.interior(g.patchElement(p)));
}

}  // namespace

Constraint constraintFor(const StructureViolation& v) {
  if (v.rhs == 1) return atLeastOne(v.zeroArcs, v.kind);
  std::vector<ArcTerm> terms;
  for (ArcId a : v.zeroArcs) terms.push_back({a, 1});
  return makeConstraint(std::move(terms), ConstraintSense::kGreaterEqual, v.rhs, v.kind);
}

std::vector<StructureViolation> findSeparationViolations(const tmesh::TMesh& tm,
                                                         const CriticalEntities& ce,
                                                         const IntegerGridGraph& g) {
  std::vector<StructureViolation> out;
  for (std::size_t fi = 0; fi < ce.entities.size(); ++fi) {
    const auto f = static_cast<std::int32_t>(fi);
    const CriticalEntity& F = ce.entities[fi];

    // Unproblematic region: reachable while staying on F and its neighbours.
    BundleSearch safe(g);
    addEntityStarts(safe, g, F);
    safe.run(
        [&](ElementIndex e) {
          const std::int32_t o = ownerOf(ce, g, e);
          return o != kNoEntity && ce.areAdjacent(f, o);
        },
        [](std::int32_t) { return true; });

    BundleSearch search(g);
    addEntityStarts(search, g, F);
    std::vector<std::int32_t> violating;
    search.run([](ElementIndex) { return true; },
               [&](std::int32_t index) {
                 const SearchState& s = search.state(index);
                 const std::int32_t o = ownerOf(ce, g, s.element);
                 if (o == kNoEntity) return true;
                 if (ce.areAdjacent(f, o) && subtractAll(s.box, safe.reached(s.element)).empty())
                   return true;
                 violating.push_back(index);
                 return false;  // nearest violation in this direction: do not search past it
               });

    for (std::int32_t index : violating) {
      StructureViolation v;
      v.kind = ConstraintKind::kSeparation;
      v.entityA = f;
      v.entityB = ownerOf(ce, g, search.state(index).element);
      v.arcPath = arcPathOfSearchPath(tm, g, search, search.pathTo(index));
      v.zeroArcs = zeroArcsOn(v.arcPath, g.q());
      v.description = std::string(toString(F.kind)) + " " + std::to_string(f) + " meets " +
                      std::string(toString(ce.entities[static_cast<std::size_t>(v.entityB)].kind)) +
                      " " + std::to_string(v.entityB);
      out.push_back(std::move(v));
    }
  }
  return out;
}

}  // namespace flexhex::quant
