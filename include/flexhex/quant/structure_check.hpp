#pragma once
/// Lazy structure checks on a quantization (paper §4.1, §4.3; DESIGN §3.4): each finds
/// violations in the integer-grid graph of the current q and turns each into an arc path
/// whose currently-zero arcs must not all stay zero (Σ ≥ 1, direction agnostic, §4.1.4).

#include <string>
#include <vector>

#include "flexhex/quant/constraint.hpp"
#include "flexhex/quant/critical_entities.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"

namespace flexhex::quant {

struct StructureViolation {
  ConstraintKind kind = ConstraintKind::kSeparation;
  std::int32_t entityA = kNoEntity, entityB = kNoEntity;
  /// Arc path homotopic to the violating link path.
  std::vector<ArcId> arcPath;
  /// The arcs of arcPath with q = 0 (the constraint's support); empty if none was found,
  /// which the lazy loop reports as an internal failure.
  std::vector<ArcId> zeroArcs;
  /// The constraint is Σ_{zeroArcs} q ≥ rhs: 1 for the paper's checks (the arcs must not all
  /// stay zero), more for rules that lengthen a loop (multi_edge.hpp).
  long rhs = 1;
  /// Index violations (flexible_checks.hpp): which out-of-bounds cluster of this check's call
  /// the row splits (0, 1, …), so that the rows of one cluster can be told apart from the
  /// others' (QuantizeOptions::clusterBranches); −1 for every other check.
  std::int32_t cluster = -1;
  /// Index violations: the cluster's index sum and its member arcs (each once).
  int clusterIndex = 0;
  std::vector<ArcId> clusterArcs;
  std::string description;
};

/// Feature separation (§4.1.2): from every critical entity F, first the grid points reachable
/// without leaving F and its adjacent entities are marked unproblematic; then a Dijkstra
/// search from F reports every settled bundle — node, arc interior or patch interior — that
/// lies on a critical element and is not unproblematic, and does not search past it (nearest
/// violations per sector, §4.1.3).
std::vector<StructureViolation> findSeparationViolations(const tmesh::TMesh& tm,
                                                         const CriticalEntities& entities,
                                                         const IntegerGridGraph& graph);

/// The constraint Σ_{zero arcs of v} q ≥ v.rhs.
Constraint constraintFor(const StructureViolation& v);

}  // namespace flexhex::quant
