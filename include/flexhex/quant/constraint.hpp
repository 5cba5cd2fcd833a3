#pragma once
/// Quantization constraints: one small type, Σ c_a q_a (= | ≥) r over arcs (paper eq. 2,
/// DESIGN §3.4), tagged with why it exists.

#include <cstdint>
#include <string>
#include <vector>

#include "flexhex/core/id.hpp"
#include "flexhex/quant/quantization.hpp"

namespace flexhex::quant {

using core::ArcId;

enum class ConstraintSense : std::uint8_t { kEqual, kGreaterEqual };

/// Where a constraint comes from (for reports and tests).
enum class ConstraintKind : std::uint8_t {
  kConsistency,    ///< opposite patch sides have equal total length (2 per patch)
  kNonNegative,    ///< a single arc ≥ 0 (normally a variable bound, listed for completeness)
  kCurveLength,    ///< a priori: a critical curve keeps length ≥ 1 (§4.2)
  kSeparation,     ///< lazy: two critical entities must not merge (§4.1)
  kTopology,       ///< lazy: an incontractible loop must not collapse (§4.3.1)
  kSingularIndex,  ///< lazy: a singularity cluster out of the index bounds must split (§4.3.2)
  kSelfAdjacency,  ///< a priori: a block glued to itself keeps ≥ 3 hexes between its two sides
  kMultiEdge,      ///< lazy (ours): a loop of two hex edges must grow to ≥ 3 (multi_edge.hpp)
  /// given (ours): a block-structured layout whose refinement was refused must not keep its
  /// collapsed arcs there (pipeline/meshability_cut.hpp), QuantizeOptions::extraRows
  kMeshability,
};

std::string_view toString(ConstraintKind kind);

struct ArcTerm {
  ArcId arc;
  int coeff;
};

struct Constraint {
  std::vector<ArcTerm> terms;  ///< sorted by arc, no zero coefficients, no repeated arcs
  ConstraintSense sense = ConstraintSense::kGreaterEqual;
  long rhs = 0;
  ConstraintKind kind = ConstraintKind::kConsistency;

  /// Value of Σ c_a q_a for arc lengths q (indexed by arc).
  [[nodiscard]] long lhs(const Quantization& q) const;
  [[nodiscard]] bool isSatisfied(const Quantization& q) const;
};

/// Builds a constraint from possibly repeated terms: merges coefficients, drops zeros, sorts.
Constraint makeConstraint(std::vector<ArcTerm> terms, ConstraintSense sense, long rhs,
                          ConstraintKind kind);

/// "Σ q_a ≥ 1" over a set of arcs (deduplicated).
Constraint atLeastOne(std::vector<ArcId> arcs, ConstraintKind kind);

}  // namespace flexhex::quant
