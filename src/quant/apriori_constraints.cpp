#include "flexhex/quant/apriori_constraints.hpp"

namespace flexhex::quant {

std::vector<Constraint> consistencyConstraints(const tmesh::TMesh& tm) {
  std::vector<Constraint> out;
  for (const tmesh::Patch& p : tm.patches) {
    for (int pair = 0; pair < 2; ++pair) {
      std::vector<ArcTerm> terms;
      for (const tmesh::SideArc& sa : p.sides[pair]) terms.push_back({sa.arc, 1});
      for (const tmesh::SideArc& sa : p.sides[pair + 2]) terms.push_back({sa.arc, -1});
      Constraint c = makeConstraint(std::move(terms), ConstraintSense::kEqual, 0,
                                    ConstraintKind::kConsistency);
      if (!c.terms.empty()) out.push_back(std::move(c));
    }
  }
  return out;
}

std::vector<Constraint> curveLengthConstraints(const CriticalEntities& entities) {
  std::vector<Constraint> out;
  for (const CriticalEntity& e : entities.entities)
    if (e.isCurve() && !e.arcs.empty())
      out.push_back(atLeastOne(e.arcs, ConstraintKind::kCurveLength));
  return out;
}

std::vector<Constraint> selfAdjacencyConstraints(const tmesh::TMesh& tm) {
  std::vector<Constraint> out;
  for (const tmesh::Patch& p : tm.patches) {
    if (p.isBoundary() || p.blocks[0] != p.blocks[1]) continue;
    const tmesh::Block& block = tm.blocks[p.blocks[0]];
    const int axis = core::axisIndex(block.patches[p.blockPatch[0]].side.axis());
    std::vector<ArcTerm> terms;
    for (std::uint32_t k : block.boxEdges[4 * axis]) terms.push_back({block.arcs[k].arc, 1});
    out.push_back(makeConstraint(std::move(terms), ConstraintSense::kGreaterEqual, 3,
                                 ConstraintKind::kSelfAdjacency));
  }
  return out;
}

}  // namespace flexhex::quant
