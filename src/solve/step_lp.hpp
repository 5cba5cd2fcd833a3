#pragma once
/// Internal: the integer-sheet LP of ISP (paper App. A). Over Δ⁺, Δ⁻ ≥ 0 with x' = x + Δ⁺ − Δ⁻:
///
///     min Σ_j up_j Δ⁺_j + down_j Δ⁻_j
///     s.t. every row holds for x',  Δ⁻_j ≤ x_j,  Δ⁺_j ≤ upper_j − x_j,
///          Δ^s_i ≥ 1 and Δ^{−s}_i = 0 for each forced (i, s).
///
/// The constraint matrix never changes (rows on x' become rows on Δ with right-hand side
/// rhs − a·x), so one Clp model is built once and only bounds and costs are rewritten per
/// solve; each solve runs the dual simplex from the slack basis, which is dual feasible because
/// all costs are positive.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ClpSimplex.hpp"
#include "coin_mip.hpp"
#include "normalized_program.hpp"
#include "objective_state.hpp"

namespace flexhex::solve::detail {

/// Δ^sign_var ≥ 1 (sign ±1) and the opposite direction fixed to 0.
struct ForcedMove {
  std::uint32_t var = 0;
  int sign = 1;
};

enum class StepOutcome {
  kStep,        ///< an integral step (possibly empty) keeping all rows was found
  kFractional,  ///< the LP optimum is fractional and rounding it breaks a row or bound
  kInfeasible,  ///< no step exists (LP infeasible, or MIP proven infeasible)
  kFailed,      ///< Clp/Cbc trouble or the MIP hit its time limit without a solution
};

class StepLp {
 public:
  explicit StepLp(const NormalizedProgram& program);

  /// Solve the LP at `x` with costs `up`, `down` (> 0, one per variable). On kStep, `step`
  /// holds the nonzero integral changes (x + step satisfies every row and bound).
  StepOutcome solve(const std::vector<long>& x, const std::vector<double>& up,
                    const std::vector<double>& down, const std::vector<ForcedMove>& forced,
                    std::vector<Change>& step);
  /// The same problem with Δ integer, by Cbc within `seconds`.
  StepOutcome solveInteger(const std::vector<long>& x, const std::vector<double>& up,
                           const std::vector<double>& down, const std::vector<ForcedMove>& forced,
                           double seconds, std::vector<Change>& step);

  [[nodiscard]] std::size_t lpSolves() const { return lpSolves_; }
  [[nodiscard]] std::size_t mipSolves() const { return mipSolves_; }

 private:
  void setUp(const std::vector<long>& x, const std::vector<double>& up,
             const std::vector<double>& down, const std::vector<ForcedMove>& forced);
  /// Rounds `delta` (2n entries) into `step`; true if x + step satisfies all rows and bounds.
  bool roundStep(const std::vector<long>& x, const double* delta, std::vector<Change>& step,
                 bool& integral);

  const NormalizedProgram* program_;
  QuietMessageHandler handler_;
  ClpSimplex model_;
  std::vector<long> trial_;
  std::size_t lpSolves_ = 0;
  std::size_t mipSolves_ = 0;
};

}  // namespace flexhex::solve::detail
