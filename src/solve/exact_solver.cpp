#include "flexhex/solve/exact_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "coin_mip.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/solve/isp_solver.hpp"
#include "normalized_program.hpp"

namespace flexhex::solve {
namespace {

using detail::MipOutcome;
using detail::MipProblem;
using detail::MipStatus;
using detail::NormalizedProgram;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One form of the MILP: its value column y (an x column if the form is exactly 1·x_i), its
/// epigraph column z, the bounded value range and the secants added so far.
struct FormModel {
  int yCol = -1;  ///< −1 for a form without terms (constant value 0)
  int zCol = -1;
  long lo = 0, hi = 0;
  std::set<long> secants;  ///< j of the secants through (j, f(j)), (j+1, f(j+1))
};

double parabola(double target, long y) {
  const double r = static_cast<double>(y) - target;
  return r * r;
}

/// The integer nearest to `target` inside [lo, hi].
long nearestInRange(double target, long lo, long hi) {
  const double clamped =
      std::clamp(std::round(target), static_cast<double>(lo), static_cast<double>(hi));
  return static_cast<long>(clamped);
}

class ExactRun {
 public:
  ExactRun(const IntegerProgram& original, const NormalizedProgram& program,
           const ExactOptions& options, double timeLimit)
      : original_(original), program_(program), options_(options), timeLimit_(timeLimit) {}

  SolveResult run(const std::vector<long>& warmStart);

 private:
  [[nodiscard]] double remaining() const { return std::max(0.0, timeLimit_ - clock_.seconds()); }
  /// Range of Σ coeff·x over 0 ≤ x ≤ upper, saturated at ±1e15 (effectively unbounded).
  void boxRange(const detail::Form& form, double& lo, double& hi) const;
  void computeRanges();
  void buildModel();
  void addSecant(std::size_t k, long j);
  [[nodiscard]] std::vector<double> startVector(const std::vector<long>& x) const;
  /// Secants violated at the MIP solution `mip` are added; returns how many.
  std::size_t addViolatedSecants(const std::vector<double>& mip);

  const IntegerProgram& original_;
  const NormalizedProgram& program_;
  const ExactOptions& options_;
  double timeLimit_;
  core::Stopwatch clock_;
  std::vector<long> incumbent_;
  double incumbentValue_ = kInf;
  std::vector<FormModel> forms_;
  std::vector<double> xLower_, xUpper_;
  MipProblem mip_;
  std::size_t totalSecants_ = 0;
};

void ExactRun::boxRange(const detail::Form& form, double& lo, double& hi) const {
  constexpr double kHuge = 1e15;
  lo = 0, hi = 0;
  for (const detail::Term& t : form.terms) {
    const long u = program_.upper[t.var];
    const double reach = u == detail::kNoUpper ? kHuge : static_cast<double>(std::abs(t.coeff) * u);
    (t.coeff > 0 ? hi : lo) += t.coeff > 0 ? reach : -reach;
  }
  lo = std::max(lo, -kHuge);
  hi = std::min(hi, kHuge);
}

void ExactRun::computeRanges() {
  // Any point better than the incumbent (value D) has, for every form k,
  //   w_k (y_k − c_k)² ≤ D − Σ_{l≠k} w_l min_{y ∈ range_l ∩ ℤ} (y − c_l)²,
  // so y_k lies within c_k ± radius; the bounds are valid for every optimal point.
  const std::size_t numForms = program_.forms.size();
  forms_.assign(numForms, {});
  std::vector<double> boxLo(numForms), boxHi(numForms), minimum(numForms);
  double minimumSum = 0;
  for (std::size_t k = 0; k < numForms; ++k) {
    const detail::Form& form = program_.forms[k];
    boxRange(form, boxLo[k], boxHi[k]);
    const long nearest =
        nearestInRange(form.target, static_cast<long>(boxLo[k]), static_cast<long>(boxHi[k]));
    minimum[k] = form.weight * parabola(form.target, nearest);
    minimumSum += minimum[k];
  }
  for (std::size_t k = 0; k < numForms; ++k) {
    const detail::Form& form = program_.forms[k];
    const double slack = std::max(0.0, incumbentValue_ - (minimumSum - minimum[k]));
    const double radius = std::sqrt(slack / form.weight);
    const double margin = 1e-7 * (1.0 + radius + std::abs(form.target));
    FormModel& fm = forms_[k];
    fm.lo = static_cast<long>(std::max(boxLo[k], std::ceil(form.target - radius - margin)));
    fm.hi = static_cast<long>(std::min(boxHi[k], std::floor(form.target + radius + margin)));
    // The incumbent itself must stay representable (guards against rounding in the radius).
    const long incumbentValue = detail::activity(form.terms, incumbent_);
    fm.lo = std::min(fm.lo, incumbentValue);
    fm.hi = std::max(fm.hi, incumbentValue);
  }
}

void ExactRun::addSecant(std::size_t k, long j) {
  FormModel& fm = forms_[k];
  if (j < fm.lo || j >= fm.hi || !fm.secants.insert(j).second) return;
  // z ≥ f(j) + s (y − j), s = f(j+1) − f(j) = 2j + 1 − 2c.
  const double c = program_.forms[k].target;
  const double slope = 2.0 * static_cast<double>(j) + 1.0 - 2.0 * c;
  mip_.addRow({{fm.zCol, 1.0}, {fm.yCol, -slope}}, parabola(c, j) - slope * static_cast<double>(j),
              kInf);
  ++totalSecants_;
}

void ExactRun::buildModel() {
  const std::size_t n = program_.numVars;
  xLower_.assign(n, 0.0);
  xUpper_.assign(n, kInf);
  for (std::size_t i = 0; i < n; ++i)
    if (program_.upper[i] != detail::kNoUpper) xUpper_[i] = static_cast<double>(program_.upper[i]);
  // Forms that are exactly 1·x_i use x_i as their value column; intersect the ranges first.
  for (std::size_t k = 0; k < forms_.size(); ++k) {
    const detail::Form& form = program_.forms[k];
    if (form.terms.size() == 1 && form.terms[0].coeff == 1) {
      const std::uint32_t i = form.terms[0].var;
      xLower_[i] = std::max(xLower_[i], static_cast<double>(forms_[k].lo));
      xUpper_[i] = std::min(xUpper_[i], static_cast<double>(forms_[k].hi));
    }
  }
  for (std::size_t i = 0; i < n; ++i) mip_.addColumn(xLower_[i], xUpper_[i], 0.0, true);
  for (const detail::Row& row : program_.rows) {
    std::vector<std::pair<int, double>> entries;
    for (const detail::Term& t : row.terms)
      entries.emplace_back(static_cast<int>(t.var), static_cast<double>(t.coeff));
    const double rhs = static_cast<double>(row.rhs);
    mip_.addRow(entries, rhs, row.sense == RowSense::kEqual ? rhs : kInf);
  }
  std::size_t rangeSecants = 0;
  for (std::size_t k = 0; k < forms_.size(); ++k) {
    const detail::Form& form = program_.forms[k];
    FormModel& fm = forms_[k];
    if (form.terms.size() == 1 && form.terms[0].coeff == 1) {
      const std::uint32_t i = form.terms[0].var;
      fm.yCol = static_cast<int>(i);
      fm.lo = static_cast<long>(xLower_[i]);
      fm.hi = static_cast<long>(xUpper_[i]);
    } else if (!form.terms.empty()) {
      fm.yCol = mip_.addColumn(static_cast<double>(fm.lo), static_cast<double>(fm.hi), 0.0, true);
      std::vector<std::pair<int, double>> entries{{fm.yCol, 1.0}};
      for (const detail::Term& t : form.terms)
        entries.emplace_back(static_cast<int>(t.var), -static_cast<double>(t.coeff));
      mip_.addRow(entries, 0.0, 0.0);
    } else {
      fm.lo = fm.hi = 0;
    }
    // z ≥ min over the range, exact when the range is a single value (no secant needed).
    const double zMin = parabola(form.target, nearestInRange(form.target, fm.lo, fm.hi));
    fm.zCol = mip_.addColumn(zMin, kInf, form.weight, false);
    rangeSecants += static_cast<std::size_t>(fm.hi - fm.lo);
  }
  const bool full = rangeSecants <= options_.fullSecantLimit;
  for (std::size_t k = 0; k < forms_.size(); ++k) {
    const FormModel& fm = forms_[k];
    if (full) {
      for (long j = fm.lo; j < fm.hi; ++j) addSecant(k, j);
      continue;
    }
    // Outer approximation start: secants around the target and through the incumbent.
    const long floorTarget = static_cast<long>(std::floor(program_.forms[k].target));
    for (long j = floorTarget - 1; j <= floorTarget + 1; ++j) addSecant(k, j);
    const long y = detail::activity(program_.forms[k].terms, incumbent_);
    addSecant(k, y - 1);
    addSecant(k, y);
  }
}

std::vector<double> ExactRun::startVector(const std::vector<long>& x) const {
  std::vector<double> start(static_cast<std::size_t>(mip_.numCols()), 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) start[i] = static_cast<double>(x[i]);
  for (std::size_t k = 0; k < forms_.size(); ++k) {
    const long y = detail::activity(program_.forms[k].terms, x);
    if (forms_[k].yCol >= 0)
      start[static_cast<std::size_t>(forms_[k].yCol)] = static_cast<double>(y);
    start[static_cast<std::size_t>(forms_[k].zCol)] = parabola(program_.forms[k].target, y);
  }
  return start;
}

std::size_t ExactRun::addViolatedSecants(const std::vector<double>& mip) {
  std::size_t added = 0;
  for (std::size_t k = 0; k < forms_.size(); ++k) {
    const FormModel& fm = forms_[k];
    if (fm.yCol < 0) continue;
    const long y = std::lround(mip[static_cast<std::size_t>(fm.yCol)]);
    const double f = parabola(program_.forms[k].target, y);
    if (mip[static_cast<std::size_t>(fm.zCol)] >= f - 1e-9 * (1.0 + f)) continue;
    const std::size_t before = totalSecants_;
    addSecant(k, y - 1);
    addSecant(k, y);
    added += totalSecants_ - before;
  }
  return added;
}

SolveResult ExactRun::run(const std::vector<long>& warmStart) {
  SolveResult result;
  result.objective = kInf;
  result.lowerBound = -kInf;

  // 1. Incumbent from ISP; its repair step also decides feasibility.
  // The repair may use the whole budget (it decides feasibility); the descent gets its share.
  IspOptions ispOptions;
  ispOptions.maxDescentSeconds = timeLimit_ * options_.heuristicTimeFraction;
  SolveOptions heuristic;
  heuristic.timeLimitSeconds = timeLimit_;
  heuristic.warmStart = warmStart;
  const SolveResult isp = makeIspSolver(ispOptions)->solve(original_, heuristic);
  result.lpSolves = isp.lpSolves;
  result.mipSolves = isp.mipSolves;
  if (isp.status == SolveStatus::kInfeasible || isp.status == SolveStatus::kFailed) {
    result.status = isp.status;
    result.lowerBound = isp.lowerBound;
    result.message = "exact: " + isp.message;
    result.seconds = clock_.seconds();
    return result;
  }
  incumbent_ = isp.x;
  incumbentValue_ = isp.objective;

  // 2. Bounded MILP, 3. rounds of Cbc with lazily added secants.
  computeRanges();
  buildModel();
  std::size_t rounds = 0;
  bool optimal = false;
  std::string stop = "time limit";
  while (remaining() > 0) {
    detail::MipSettings settings;
    settings.seconds = remaining();
    settings.absoluteGap = 1e-10 * (1.0 + incumbentValue_);
    settings.start = startVector(incumbent_);
    const MipOutcome outcome = detail::solveMip(mip_, settings);
    ++rounds;
    ++result.mipSolves;
    if (outcome.status == MipStatus::kInfeasible || outcome.status == MipStatus::kFailed) {
      stop = "Cbc failed on a model the incumbent satisfies";
      break;
    }
    result.lowerBound = std::max(result.lowerBound, outcome.bound);
    if (!outcome.x.empty()) {
      std::vector<long> x(program_.numVars);
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::lround(outcome.x[i]);
      if (detail::satisfies(program_, x)) {
        const double value = evaluate(original_, x);
        if (value < incumbentValue_) incumbent_ = std::move(x), incumbentValue_ = value;
      }
    }
    if (outcome.status != MipStatus::kOptimal) break;
    if (addViolatedSecants(outcome.x) == 0) {
      // No secant is violated: the relaxation's optimum is attained by a feasible point.
      optimal = true;
      result.lowerBound = std::max(result.lowerBound, outcome.objective);
      break;
    }
  }
  result.status = optimal ? SolveStatus::kOptimal : SolveStatus::kFeasible;
  result.x = incumbent_;
  result.objective = evaluate(original_, incumbent_);
  result.lowerBound = std::min(result.lowerBound, result.objective);
  const double gap = result.objective - result.lowerBound;
  result.message =
      "exact: " + std::to_string(rounds) + " Cbc rounds, " + std::to_string(totalSecants_) +
      " secants, " + std::to_string(mip_.numCols()) + " columns, " +
      std::to_string(mip_.numRows()) + " rows; " +
      (optimal ? std::string("optimal") : "stopped (" + stop + "), gap " + std::to_string(gap));
  result.seconds = clock_.seconds();
  return result;
}

class ExactSolver final : public Solver {
 public:
  explicit ExactSolver(const ExactOptions& options) : options_(options) {
    if (!(options.heuristicTimeFraction >= 0 && options.heuristicTimeFraction < 1))
      throw core::Error(core::ErrorCode::kInvalidArgument,
                        "exact: heuristicTimeFraction must be in [0, 1)");
  }

  [[nodiscard]] std::string name() const override { return "exact"; }

  SolveResult solve(const IntegerProgram& program, const SolveOptions& options) override {
    const NormalizedProgram normalized = detail::normalize(program);
    ExactRun run(program, normalized, options_, options.timeLimitSeconds);
    return run.run(options.warmStart);
  }

 private:
  ExactOptions options_;
};

}  // namespace

std::unique_ptr<Solver> makeExactSolver(const ExactOptions& options) {
  return std::make_unique<ExactSolver>(options);
}

std::unique_ptr<Solver> makeExactSolver() {
  return makeExactSolver(ExactOptions{});
}

}  // namespace flexhex::solve
