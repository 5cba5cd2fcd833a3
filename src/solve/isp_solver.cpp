#include "flexhex/solve/isp_solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "flexhex/core/error.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "normalized_program.hpp"
#include "objective_state.hpp"
#include "step_lp.hpp"

namespace flexhex::solve {
namespace {

using detail::Change;
using detail::ForcedMove;
using detail::NormalizedProgram;
using detail::ObjectiveState;
using detail::StepLp;
using detail::StepOutcome;

/// A target direction counts only if the target is more than half a unit away: closer, an
/// isolated unit step towards it overshoots and cannot decrease that variable's own distance.
constexpr double kDirectionThreshold = 0.5;

/// Which favourability the tiers are based on (App. A, "LP weights").
enum class Tiering {
  kIsolatedChange,  ///< t = ±(x* − x): exactly the sign/size of an isolated unit change of f
  kTargetOrOptimum  ///< t = max(±(ℓ − x), ±(x* − x))
};

/// Strict decrease required to accept a step (relative to the current objective).
double improvementTolerance(double value) {
  return 1e-12 * (1.0 + std::abs(value));
}

class IspRun {
 public:
  IspRun(const NormalizedProgram& program, const IspOptions& options, double timeLimit)
      : program_(program),
        options_(options),
        timeLimit_(timeLimit),
        lp_(program),
        up_(program.numVars),
        down_(program.numVars),
        touchedAt_(program.numVars, 0),
        failedAt_(program.numVars, {0, 0}),
        varRows_(program.numVars) {
    for (std::size_t r = 0; r < program.rows.size(); ++r)
      for (const detail::Term& t : program.rows[r].terms)
        varRows_[t.var].push_back(static_cast<std::uint32_t>(r));
  }

  SolveResult run(const IntegerProgram& original, std::vector<long> start);

 private:
  [[nodiscard]] bool timeUp() const { return clock_.seconds() >= timeLimit_; }
  [[nodiscard]] double remaining() const { return std::max(0.0, timeLimit_ - clock_.seconds()); }
  [[nodiscard]] double tierWeight(double favourability) const;
  [[nodiscard]] double targetOf(const ObjectiveState& state, std::uint32_t var) const;
  void computeWeights(const ObjectiveState& state, Tiering tiering);
  /// Repair the start point; returns false (and sets result_) if infeasible or failed.
  bool repair(std::vector<long>& x);
  /// One forced LP step; applies it and returns true iff it strictly decreases f.
  bool tryStep(ObjectiveState& state, const std::vector<ForcedMove>& forced);
  [[nodiscard]] bool canMove(const ObjectiveState& state, ForcedMove move) const;
  /// `full`: try every candidate; otherwise skip those that failed since the last accepted
  /// step that touched their neighbourhood.
  bool sweep(ObjectiveState& state, bool full);
  bool pairRound(ObjectiveState& state);
  /// Records an accepted step: bumps the generation of every variable sharing a row or form
  /// with a changed one.
  void markTouched(const std::vector<Change>& step);

  const NormalizedProgram& program_;
  const IspOptions& options_;
  double timeLimit_;
  core::Stopwatch clock_;
  StepLp lp_;
  std::vector<double> up_, down_;
  std::vector<Change> step_;
  SolveResult result_;
  std::size_t steps_ = 0, pairSteps_ = 0, fallbackMips_ = 0, sweeps_ = 0;
  // Candidate skipping: a (variable, direction) that failed at generation g is not retried in a
  // partial sweep until a later step touches its neighbourhood. Sheets can reach further than
  // one ring, so every descent ends with a full sweep (the local-minimum certificate).
  std::size_t generation_ = 1;
  std::vector<std::size_t> touchedAt_;
  std::vector<std::array<std::size_t, 2>> failedAt_;
  std::vector<std::vector<std::uint32_t>> varRows_;
  std::string repairedBy_;
};

double IspRun::tierWeight(double favourability) const {
  // An isolated unit step changes f by curvature·(1 − 2t): t > 3/4 decreases f by more than
  // half the curvature, t < 1/4 increases it by more than half; in between f barely changes.
  if (favourability > 0.75) return options_.weightLow;
  if (favourability >= 0.25) return options_.weightMedium;
  return options_.weightHigh;
}

double IspRun::targetOf(const ObjectiveState& state, std::uint32_t var) const {
  return program_.varTarget.empty() ? state.singleVariableOptimum(var) : program_.varTarget[var];
}

void IspRun::computeWeights(const ObjectiveState& state, Tiering tiering) {
  for (std::uint32_t j = 0; j < program_.numVars; ++j) {
    const double x = static_cast<double>(state.x()[j]);
    // With zero curvature an isolated step does not change f at all: "barely" (t = 1/2).
    double tUp = 0.5, tDown = 0.5;
    if (state.curvature(j) > 0) {
      const double optimum = state.singleVariableOptimum(j);
      tUp = optimum - x;
      tDown = x - optimum;
    }
    if (tiering == Tiering::kTargetOrOptimum && !program_.varTarget.empty()) {
      tUp = std::max(tUp, program_.varTarget[j] - x);
      tDown = std::max(tDown, x - program_.varTarget[j]);
    }
    up_[j] = tierWeight(tUp);
    down_[j] = tierWeight(tDown);
  }
}

bool IspRun::repair(std::vector<long>& x) {
  if (detail::satisfies(program_, x)) return true;
  const ObjectiveState state(program_, x);
  computeWeights(state, Tiering::kIsolatedChange);
  StepOutcome outcome = lp_.solve(x, up_, down_, {}, step_);
  repairedBy_ = "LP";
  if (outcome == StepOutcome::kFractional) {
    // Rows beyond patch consistency can make the minimal L1 step fractional; the integer
    // version decides feasibility exactly.
    outcome = lp_.solveInteger(x, up_, down_, {}, remaining(), step_);
    repairedBy_ = "MIP";
  }
  if (outcome == StepOutcome::kInfeasible) {
    result_.status = SolveStatus::kInfeasible;
    result_.lowerBound = std::numeric_limits<double>::infinity();
    result_.message = "isp: no integer point satisfies the rows (" + repairedBy_ +
                      " of the repair step is infeasible)";
    return false;
  }
  if (outcome != StepOutcome::kStep) {
    result_.status = SolveStatus::kFailed;
    result_.message = "isp: could not repair the start point (" + repairedBy_ +
                      (timeUp() ? " hit the time limit)" : " failed)");
    return false;
  }
  for (const Change& c : step_) x[c.var] += c.delta;
  return true;
}

bool IspRun::tryStep(ObjectiveState& state, const std::vector<ForcedMove>& forced) {
  const double tolerance = improvementTolerance(state.value());
  for (const Tiering tiering : {Tiering::kIsolatedChange, Tiering::kTargetOrOptimum}) {
    if (tiering == Tiering::kTargetOrOptimum &&
        (!options_.alternativeWeights || program_.varTarget.empty()))
      break;
    if (timeUp()) return false;
    computeWeights(state, tiering);
    StepOutcome outcome = lp_.solve(state.x(), up_, down_, forced, step_);
    if (outcome == StepOutcome::kFractional && options_.mipFallback) {
      ++fallbackMips_;
      outcome = lp_.solveInteger(state.x(), up_, down_, forced,
                                 std::min(options_.mipTimeLimitSeconds, remaining()), step_);
    }
    if (outcome != StepOutcome::kStep) continue;
    if (state.deltaFor(step_) < -tolerance) {
      state.apply(step_);
      markTouched(step_);
      ++steps_;
      return true;
    }
  }
  return false;
}

bool IspRun::canMove(const ObjectiveState& state, ForcedMove move) const {
  const long x = state.x()[move.var];
  return move.sign > 0 ? x < program_.upper[move.var] : x > 0;
}

void IspRun::markTouched(const std::vector<Change>& step) {
  ++generation_;
  for (const Change& c : step) {
    touchedAt_[c.var] = generation_;
    for (const std::uint32_t r : varRows_[c.var])
      for (const detail::Term& t : program_.rows[r].terms) touchedAt_[t.var] = generation_;
    for (const detail::Incidence& inc : program_.varForms[c.var])
      for (const detail::Term& t : program_.forms[inc.form].terms) touchedAt_[t.var] = generation_;
  }
}

bool IspRun::sweep(ObjectiveState& state, bool full) {
  ++sweeps_;
  std::vector<std::pair<double, std::uint32_t>> order;
  for (std::uint32_t j = 0; j < program_.numVars; ++j)
    order.emplace_back(std::abs(static_cast<double>(state.x()[j]) - targetOf(state, j)), j);
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  });
  bool improved = false;
  for (const auto& [key, j] : order) {
    if (timeUp()) break;
    const double x = static_cast<double>(state.x()[j]);
    // Directions: towards ℓ_j, then towards x_j* (App. A), each only if more than half a unit
    // away; at most two LPs (×2 tierings) per variable.
    std::vector<int> directions;
    const double target = targetOf(state, j);
    if (std::abs(target - x) > kDirectionThreshold) directions.push_back(target > x ? 1 : -1);
    const double optimum = state.singleVariableOptimum(j);
    if (std::abs(optimum - x) > kDirectionThreshold) {
      const int sign = optimum > x ? 1 : -1;
      if (directions.empty() || directions.front() != sign) directions.push_back(sign);
    }
    for (const int sign : directions) {
      const ForcedMove move{j, sign};
      std::size_t& failed = failedAt_[j][sign > 0 ? 0 : 1];
      if (!canMove(state, move) ||
          (!full && options_.skipUntouched && failed > 0 && failed >= touchedAt_[j]))
        continue;
      if (tryStep(state, {move})) {
        improved = true;
        break;
      }
      failed = generation_;
    }
  }
  return improved;
}

bool IspRun::pairRound(ObjectiveState& state) {
  // Candidate pairs: variables sharing a form, moved so that this form keeps its value
  // (+1/−1 for equal coefficient signs, +1/+1 or −1/−1 for opposite ones). Only pairs whose
  // isolated move decreases f get an LP: these are the local minima of App. A item 3 (coupled
  // via F, independent via rows). Pairs are enumerated form by form, not materialised (long
  // feature paths have many), and an LP-tried pair is not tried again in this round.
  std::set<std::tuple<std::uint32_t, std::uint32_t, int, int>> tried;
  std::vector<Change> isolated(2);
  bool improved = false;
  for (const detail::Form& form : program_.forms)
    for (std::size_t a = 0; a < form.terms.size(); ++a)
      for (std::size_t b = a + 1; b < form.terms.size(); ++b) {
        const detail::Term& ta = form.terms[a];
        const detail::Term& tb = form.terms[b];
        const int keep = (ta.coeff > 0) == (tb.coeff > 0) ? -1 : 1;
        for (const int si : {1, -1}) {
          if (timeUp()) return improved;
          const ForcedMove first{ta.var, si}, second{tb.var, si * keep};
          if (!canMove(state, first) || !canMove(state, second)) continue;
          isolated[0] = {first.var, first.sign};
          isolated[1] = {second.var, second.sign};
          if (state.deltaFor(isolated) >= -improvementTolerance(state.value())) continue;
          if (!tried.emplace(first.var, second.var, first.sign, second.sign).second) continue;
          if (tryStep(state, {first, second})) {
            ++pairSteps_;
            improved = true;
          }
        }
      }
  return improved;
}

SolveResult IspRun::run(const IntegerProgram& original, std::vector<long> start) {
  result_.lowerBound = -std::numeric_limits<double>::infinity();
  result_.objective = std::numeric_limits<double>::infinity();
  if (repair(start)) {
    timeLimit_ = std::min(timeLimit_, clock_.seconds() + options_.maxDescentSeconds);
    ObjectiveState state(program_, std::move(start));
    bool stoppedByTime = false;
    while (true) {
      if (sweep(state, false)) continue;
      if (!timeUp() && sweep(state, true)) continue;
      if (timeUp()) {
        stoppedByTime = true;
        break;
      }
      if (options_.pairMoves && pairRound(state)) continue;
      stoppedByTime = timeUp();
      break;
    }
    result_.status = SolveStatus::kFeasible;
    result_.x = state.x();
    result_.objective = evaluate(original, result_.x);
    result_.message =
        "isp: " +
        (repairedBy_.empty() ? std::string("start feasible") : "start repaired by " + repairedBy_) +
        ", " + std::to_string(sweeps_) + " sweeps, " + std::to_string(steps_) + " steps (" +
        std::to_string(pairSteps_) + " pair moves), " + std::to_string(fallbackMips_) +
        " fractional steps re-solved as MIP; stopped: " +
        (stoppedByTime ? "time limit" : "no improving step");
  }
  result_.lpSolves = lp_.lpSolves();
  result_.mipSolves = lp_.mipSolves();
  result_.seconds = clock_.seconds();
  return result_;
}

class IspSolver final : public Solver {
 public:
  explicit IspSolver(const IspOptions& options) : options_(options) {
    if (!(options.weightLow > 0 && options.weightLow <= options.weightMedium &&
          options.weightMedium <= options.weightHigh && std::isfinite(options.weightHigh)))
      throw core::Error(core::ErrorCode::kInvalidArgument,
                        "isp: weights must satisfy 0 < low <= medium <= high < inf");
    if (!(options.maxDescentSeconds >= 0) || !(options.mipTimeLimitSeconds > 0))
      throw core::Error(core::ErrorCode::kInvalidArgument,
                        "isp: maxDescentSeconds must be >= 0 and mipTimeLimitSeconds > 0");
  }

  [[nodiscard]] std::string name() const override { return "isp"; }

  SolveResult solve(const IntegerProgram& program, const SolveOptions& options) override {
    const NormalizedProgram normalized = detail::normalize(program);
    std::vector<long> start = options.warmStart;
    if (start.empty() && options_.start == IspStart::kRoundedTarget && !program.varTarget.empty())
      for (const double t : program.varTarget) start.push_back(std::lround(t));
    start = detail::clampedStart(normalized, start);
    IspRun run(normalized, options_, options.timeLimitSeconds);
    return run.run(program, std::move(start));
  }

 private:
  IspOptions options_;
};

}  // namespace

std::unique_ptr<Solver> makeIspSolver(const IspOptions& options) {
  return std::make_unique<IspSolver>(options);
}

std::unique_ptr<Solver> makeIspSolver() {
  return makeIspSolver(IspOptions{});
}

}  // namespace flexhex::solve
