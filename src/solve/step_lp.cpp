#include "step_lp.hpp"

#include <cmath>

#include "CoinFinite.hpp"
#include "CoinPackedMatrix.hpp"

namespace flexhex::solve::detail {
namespace {

/// Distance below which an LP value counts as integral.
constexpr double kIntegralityTolerance = 1e-6;

}  // namespace

StepLp::StepLp(const NormalizedProgram& program) : program_(&program) {
  const int n = static_cast<int>(program.numVars);
  const int m = static_cast<int>(program.rows.size());
  std::vector<int> rowIndex, colIndex;
  std::vector<double> value;
  for (int r = 0; r < m; ++r)
    for (const Term& t : program.rows[static_cast<std::size_t>(r)].terms) {
      const int j = static_cast<int>(t.var);
      const double c = static_cast<double>(t.coeff);
      rowIndex.push_back(r), colIndex.push_back(j), value.push_back(c);
      rowIndex.push_back(r), colIndex.push_back(n + j), value.push_back(-c);
    }
  CoinPackedMatrix matrix(true, rowIndex.data(), colIndex.data(), value.data(),
                          static_cast<CoinBigIndex>(value.size()));
  matrix.setDimensions(m, 2 * n);
  const std::vector<double> colLower(static_cast<std::size_t>(2 * n), 0.0);
  const std::vector<double> colUpper(static_cast<std::size_t>(2 * n), COIN_DBL_MAX);
  const std::vector<double> cost(static_cast<std::size_t>(2 * n), 1.0);
  const std::vector<double> rowLower(static_cast<std::size_t>(m), 0.0);
  const std::vector<double> rowUpper(static_cast<std::size_t>(m), COIN_DBL_MAX);
  model_.passInMessageHandler(&handler_);
  model_.setLogLevel(0);
  model_.loadProblem(matrix, colLower.data(), colUpper.data(), cost.data(), rowLower.data(),
                     rowUpper.data());
  trial_.resize(program.numVars);
}

void StepLp::setUp(const std::vector<long>& x, const std::vector<double>& up,
                   const std::vector<double>& down, const std::vector<ForcedMove>& forced) {
  const std::size_t n = program_->numVars;
  for (std::size_t j = 0; j < n; ++j) {
    const int plus = static_cast<int>(j), minus = static_cast<int>(n + j);
    const long room = program_->upper[j] == kNoUpper ? kNoUpper : program_->upper[j] - x[j];
    model_.setColumnBounds(plus, 0.0, room == kNoUpper ? COIN_DBL_MAX : static_cast<double>(room));
    model_.setColumnBounds(minus, 0.0, static_cast<double>(x[j]));
    model_.setObjectiveCoefficient(plus, up[j]);
    model_.setObjectiveCoefficient(minus, down[j]);
  }
  for (const ForcedMove& f : forced) {
    const int col = static_cast<int>(f.sign > 0 ? f.var : n + f.var);
    const int other = static_cast<int>(f.sign > 0 ? n + f.var : f.var);
    model_.setColumnLower(col, 1.0);
    model_.setColumnUpper(other, 0.0);
  }
  for (std::size_t r = 0; r < program_->rows.size(); ++r) {
    const Row& row = program_->rows[r];
    const double rhs = static_cast<double>(row.rhs - activity(row.terms, x));
    model_.setRowBounds(static_cast<int>(r), rhs,
                        row.sense == RowSense::kEqual ? rhs : COIN_DBL_MAX);
  }
}

bool StepLp::roundStep(const std::vector<long>& x, const double* delta, std::vector<Change>& step,
                       bool& integral) {
  const std::size_t n = program_->numVars;
  step.clear();
  integral = true;
  for (std::size_t j = 0; j < n; ++j) {
    const double plus = std::round(delta[j]), minus = std::round(delta[n + j]);
    if (std::abs(delta[j] - plus) > kIntegralityTolerance ||
        std::abs(delta[n + j] - minus) > kIntegralityTolerance)
      integral = false;
    const long d = static_cast<long>(plus) - static_cast<long>(minus);
    trial_[j] = x[j] + d;
    if (d != 0) step.push_back({static_cast<std::uint32_t>(j), d});
  }
  return satisfies(*program_, trial_);
}

StepOutcome StepLp::solve(const std::vector<long>& x, const std::vector<double>& up,
                          const std::vector<double>& down, const std::vector<ForcedMove>& forced,
                          std::vector<Change>& step) {
  setUp(x, up, down, forced);
  ++lpSolves_;
  // From the slack basis (every Δ nonbasic at its lower bound, dual feasible as costs are
  // positive) the dual simplex needs about as many pivots as the sheet has variables; the
  // previous step's basis would first have to be undone (measured: ~10× more pivots). Bit 1
  // keeps Clp's work arrays between solves (allocation dominated otherwise: 2.5 → 0.9 ms per
  // LP at 2 000 variables).
  model_.allSlackBasis(true);
  model_.dual(0, 1);
  if (!model_.isProvenOptimal() && !model_.isProvenPrimalInfeasible()) {
    // Numerical trouble: retry with fresh work areas, then primal.
    model_.allSlackBasis(true);
    model_.dual();
    if (!model_.isProvenOptimal() && !model_.isProvenPrimalInfeasible()) model_.primal();
  }
  if (model_.isProvenPrimalInfeasible()) return StepOutcome::kInfeasible;
  if (!model_.isProvenOptimal()) return StepOutcome::kFailed;
  bool integral = false;
  if (roundStep(x, model_.primalColumnSolution(), step, integral)) return StepOutcome::kStep;
  return StepOutcome::kFractional;
}

StepOutcome StepLp::solveInteger(const std::vector<long>& x, const std::vector<double>& up,
                                 const std::vector<double>& down,
                                 const std::vector<ForcedMove>& forced, double seconds,
                                 std::vector<Change>& step) {
  setUp(x, up, down, forced);
  MipProblem mip;
  const int cols = model_.numberColumns();
  for (int c = 0; c < cols; ++c) {
    const double upper = model_.columnUpper()[c];
    mip.addColumn(model_.columnLower()[c],
                  upper >= COIN_DBL_MAX ? std::numeric_limits<double>::infinity() : upper,
                  model_.objective()[c], true);
  }
  const std::size_t n = program_->numVars;
  for (std::size_t r = 0; r < program_->rows.size(); ++r) {
    std::vector<std::pair<int, double>> entries;
    for (const Term& t : program_->rows[r].terms) {
      entries.emplace_back(static_cast<int>(t.var), static_cast<double>(t.coeff));
      entries.emplace_back(static_cast<int>(n + t.var), -static_cast<double>(t.coeff));
    }
    const double lower = model_.rowLower()[r], upper = model_.rowUpper()[r];
    mip.addRow(entries, lower,
               upper >= COIN_DBL_MAX ? std::numeric_limits<double>::infinity() : upper);
  }
  MipSettings settings;
  settings.seconds = seconds;
  settings.absoluteGap = 1e-6;  // any integral step will do; no need to prove optimality tightly
  ++mipSolves_;
  const MipOutcome outcome = solveMip(mip, settings);
  if (outcome.status == MipStatus::kInfeasible) return StepOutcome::kInfeasible;
  if (outcome.x.empty()) return StepOutcome::kFailed;
  bool integral = false;
  if (roundStep(x, outcome.x.data(), step, integral)) return StepOutcome::kStep;
  return StepOutcome::kFailed;
}

}  // namespace flexhex::solve::detail
