#pragma once
/// Internal: an IntegerProgram with merged terms (one term per variable and row/form, no zero
/// coefficients), explicit upper bounds and the variable → form incidence the solvers need.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "flexhex/solve/integer_program.hpp"

namespace flexhex::solve::detail {

/// Upper bound of a variable without one.
inline constexpr long kNoUpper = std::numeric_limits<long>::max();

struct Term {
  std::uint32_t var = 0;
  long coeff = 0;
};

struct Row {
  std::vector<Term> terms;
  RowSense sense = RowSense::kEqual;
  long rhs = 0;
};

struct Form {
  std::vector<Term> terms;
  double target = 0;
  double weight = 1;
};

/// Form `form` contains the variable with coefficient `coeff`.
struct Incidence {
  std::uint32_t form = 0;
  long coeff = 0;
};

struct NormalizedProgram {
  std::size_t numVars = 0;
  std::vector<Row> rows;
  std::vector<Form> forms;
  std::vector<long> upper;                       ///< one per variable, kNoUpper if unbounded
  std::vector<double> varTarget;                 ///< empty or one per variable
  std::vector<std::vector<Incidence>> varForms;  ///< per variable, ascending form index
};

/// Validates (throws core::Error(kInvalidArgument)) and normalizes. Forms whose terms cancel
/// entirely are kept (they contribute a constant).
NormalizedProgram normalize(const IntegerProgram& program);

/// `point` (or zeros if empty) clamped to [0, upper]; throws core::Error(kInvalidArgument) if a
/// non-empty point has the wrong size.
std::vector<long> clampedStart(const NormalizedProgram& program, const std::vector<long>& point);

/// Σ coeff·x over `terms` (exact).
long activity(const std::vector<Term>& terms, const std::vector<long>& x);

/// Whether x satisfies every row and bound.
bool satisfies(const NormalizedProgram& program, const std::vector<long>& x);

}  // namespace flexhex::solve::detail
