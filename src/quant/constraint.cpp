#include "flexhex/quant/constraint.hpp"

#include <algorithm>

namespace flexhex::quant {

std::string_view toString(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::kConsistency:
      return "consistency";
    case ConstraintKind::kNonNegative:
      return "non-negativity";
    case ConstraintKind::kCurveLength:
      return "curve length";
    case ConstraintKind::kSeparation:
      return "separation";
    case ConstraintKind::kTopology:
      return "topology";
    case ConstraintKind::kSingularIndex:
      return "singularity index";
    case ConstraintKind::kSelfAdjacency:
      return "self-adjacency";
    case ConstraintKind::kMultiEdge:
      return "multi-edge";
    case ConstraintKind::kMeshability:
      return "meshability";
  }
  return "?";
}

long Constraint::lhs(const Quantization& q) const {
  long s = 0;
  for (const ArcTerm& t : terms) s += t.coeff * q[t.arc];
  return s;
}

bool Constraint::isSatisfied(const Quantization& q) const {
  const long v = lhs(q);
  return sense == ConstraintSense::kEqual ? v == rhs : v >= rhs;
}

Constraint makeConstraint(std::vector<ArcTerm> terms, ConstraintSense sense, long rhs,
                          ConstraintKind kind) {
  std::sort(terms.begin(), terms.end(),
            [](const ArcTerm& a, const ArcTerm& b) { return a.arc < b.arc; });
  std::vector<ArcTerm> merged;
  for (const ArcTerm& t : terms) {
    if (!merged.empty() && merged.back().arc == t.arc) {
      merged.back().coeff += t.coeff;
    } else {
      merged.push_back(t);
    }
  }
  std::erase_if(merged, [](const ArcTerm& t) { return t.coeff == 0; });
  return Constraint{std::move(merged), sense, rhs, kind};
}

Constraint atLeastOne(std::vector<ArcId> arcs, ConstraintKind kind) {
  std::sort(arcs.begin(), arcs.end());
  arcs.erase(std::unique(arcs.begin(), arcs.end()), arcs.end());
  std::vector<ArcTerm> terms;
  terms.reserve(arcs.size());
  for (ArcId a : arcs) terms.push_back({a, 1});
  return Constraint{std::move(terms), ConstraintSense::kGreaterEqual, 1, kind};
}

}  // namespace flexhex::quant
