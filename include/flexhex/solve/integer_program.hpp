#pragma once
/// The integer quadratic program behind T-mesh quantization (paper §3.3 eq. (2), §5 eq. (10)):
///
///     min  Σ_k weight_k · (Σ_i coeff_ki · x_i − target_k)²
///     s.t. Σ_i coeff_ri · x_i  (= | ≥)  rhs_r      for every row r
///          0 ≤ x_i ≤ upper_i,  x_i integer.
///
/// The objective is kept as a list of squared linear forms (the primary representation; the
/// paper's `‖q − ℓ‖²_{F+λI}` is one such list, one form per path axis plus one per arc); see
/// objective_matrix.hpp for the equivalent sparse PSD matrix. Nothing here knows the T-mesh.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace flexhex::solve {

/// `coeff · x[var]`. Repeated variables inside one row or form are allowed and add up.
struct LinearTerm {
  std::uint32_t var = 0;
  int coeff = 0;
};

enum class RowSense { kEqual, kGreaterEqual };

std::string_view toString(RowSense sense);

/// `Σ coeff·x (= | ≥) rhs`. A row without terms is allowed (it is satisfied iff 0 (=|≥) rhs).
struct LinearRow {
  std::vector<LinearTerm> terms;
  RowSense sense = RowSense::kEqual;
  long rhs = 0;
};

/// One objective term: `weight · (Σ coeff·x − target)²`; weight > 0 and finite.
/// At integer x the form value `Σ coeff·x` is an integer (the exact solver relies on this).
struct SquaredForm {
  std::vector<LinearTerm> terms;
  double target = 0;
  double weight = 1;
};

/// min Σ forms  s.t. rows, x integer, 0 ≤ x ≤ upper (upper empty: no upper bounds).
struct IntegerProgram {
  std::size_t numVars = 0;
  std::vector<LinearRow> rows;
  std::vector<SquaredForm> objective;
  /// Per-variable continuous target (ℓ), used by ISP for ordering and step weights only; empty
  /// or of size numVars. It does not enter the objective: add forms for that.
  std::vector<double> varTarget;
  /// Empty (no upper bounds) or one bound ≥ 0 per variable.
  std::vector<long> upper;
};

/// Throws core::Error(kInvalidArgument) naming the first malformed item: a term referring to a
/// variable ≥ numVars, a weight that is not finite and > 0, a non-finite target,
/// varTarget/upper of the wrong size, a negative upper bound. O(size of the program).
void validate(const IntegerProgram& program);

/// Σ weight·(Σ coeff·x − target)². Form values are summed in integers, so the result is exact
/// up to the final floating-point squares. Throws core::Error(kInvalidArgument) if
/// x.size() != numVars. Does not check rows or bounds.
double evaluate(const IntegerProgram& program, const std::vector<long>& x);

/// Empty string if x satisfies all rows and bounds; else a description of the first violation
/// (bounds are checked before rows). Exact integer arithmetic. Throws
/// core::Error(kInvalidArgument) if x.size() != numVars.
std::string firstViolation(const IntegerProgram& program, const std::vector<long>& x);

/// `firstViolation(program, x).empty()`.
bool isFeasible(const IntegerProgram& program, const std::vector<long>& x);

}  // namespace flexhex::solve
