// ISP, exact and brute force on toy programs modelled on T-mesh quantization, and on seeded
// random programs (feasible by construction): exact == brute force, ISP feasible and ≥ exact.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "flexhex/solve/exact_solver.hpp"
#include "flexhex/solve/integer_program.hpp"
#include "flexhex/solve/isp_solver.hpp"
#include "flexhex/solve/solver.hpp"

using flexhex::solve::evaluate;
using flexhex::solve::ExactOptions;
using flexhex::solve::firstViolation;
using flexhex::solve::IntegerProgram;
using flexhex::solve::IspOptions;
using flexhex::solve::LinearTerm;
using flexhex::solve::RowSense;
using flexhex::solve::SolveOptions;
using flexhex::solve::SolveResult;
using flexhex::solve::SolveStatus;

namespace {

constexpr double kExactTolerance = 1e-9;

/// Adds Σ λ (x_i − ℓ_i)² and sets varTarget = ℓ.
void addArcObjective(IntegerProgram& p, const std::vector<double>& target, double lambda) {
  p.varTarget = target;
  for (std::uint32_t i = 0; i < target.size(); ++i)
    p.objective.push_back({{{i, 1}}, target[i], lambda});
}

/// Four arcs: a + b = c (one patch side is two arcs), a = d (opposite sides), c ≥ 1 (feature).
IntegerProgram chainProgram() {
  IntegerProgram p;
  p.numVars = 4;
  p.rows.push_back({{{0, 1}, {1, 1}, {2, -1}}, RowSense::kEqual, 0});
  p.rows.push_back({{{0, 1}, {3, -1}}, RowSense::kEqual, 0});
  p.rows.push_back({{{2, 1}}, RowSense::kGreaterEqual, 1});
  addArcObjective(p, {0.4, 1.7, 2.1, 0.4}, 1.0);
  p.upper = std::vector<long>(4, 4);
  return p;
}

/// A 2×2 grid of quad patches: u-arcs h[row][i] (rows 0..2, i = 0, 1), v-arcs w[col][j]
/// (cols 0..2, j = 0, 1); patch (i, j) needs h[j][i] = h[j+1][i] and w[i][j] = w[i+1][j].
/// Feature: the bottom boundary has length ≥ 1. Targets are uneven so that consistency binds.
IntegerProgram patchGridProgram() {
  IntegerProgram p;
  p.numVars = 12;
  const auto h = [](std::uint32_t row, std::uint32_t i) { return 2 * row + i; };
  const auto w = [](std::uint32_t col, std::uint32_t j) { return 6 + 2 * col + j; };
  for (std::uint32_t i = 0; i < 2; ++i)
    for (std::uint32_t j = 0; j < 2; ++j) {
      p.rows.push_back({{{h(j, i), 1}, {h(j + 1, i), -1}}, RowSense::kEqual, 0});
      p.rows.push_back({{{w(i, j), 1}, {w(i + 1, j), -1}}, RowSense::kEqual, 0});
    }
  p.rows.push_back({{{h(0, 0), 1}, {h(0, 1), 1}}, RowSense::kGreaterEqual, 1});
  addArcObjective(p, {0.4, 1.7, 0.6, 1.2, 0.3, 1.9, 1.1, 0.2, 0.8, 0.45, 1.4, 0.1}, 1.0);
  // A feature path across the grid (a + b along u should stay near 2.3).
  p.objective.push_back({{{h(1, 0), 1}, {h(1, 1), 1}}, 2.3, 2.0});
  p.upper = std::vector<long>(12, 2);
  return p;
}

/// (x0 + x1 − 1.3)² + 0.001 Σ (x_i − ℓ_i)², ℓ = (0.4, 1.7): non-separable, no rows. From
/// (1, 0) every single-variable step increases f; the pair move (−1, +1) reaches the optimum.
IntegerProgram nonSeparableProgram() {
  IntegerProgram p;
  p.numVars = 2;
  p.objective.push_back({{{0, 1}, {1, 1}}, 1.3, 1.0});
  addArcObjective(p, {0.4, 1.7}, 0.001);
  p.upper = {4, 4};
  return p;
}

/// A random program with a hidden feasible point; coefficients in {−1, 1, 2}, targets on a
/// 0.1 grid (so distinct integer points rarely tie to within the tolerances).
IntegerProgram randomProgram(std::mt19937& rng) {
  std::uniform_int_distribution<int> numVars(3, 7), coin(0, 1);
  IntegerProgram p;
  p.numVars = static_cast<std::size_t>(numVars(rng));
  const long top = 3;
  p.upper.assign(p.numVars, top);
  std::uniform_int_distribution<long> value(0, top);
  std::vector<long> hidden(p.numVars);
  for (long& v : hidden) v = value(rng);
  std::uniform_int_distribution<std::uint32_t> var(0, static_cast<std::uint32_t>(p.numVars - 1));
  std::uniform_int_distribution<int> coeffPick(0, 5), numTerms(2, 3), numRows(1, 4);
  const auto randomTerms = [&] {
    std::vector<LinearTerm> terms;
    const int count = numTerms(rng);
    for (int t = 0; t < count; ++t) {
      const int pick = coeffPick(rng);
      terms.push_back({var(rng), pick < 3 ? 1 : (pick < 5 ? -1 : 2)});
    }
    return terms;
  };
  const int rows = numRows(rng);
  for (int r = 0; r < rows; ++r) {
    std::vector<LinearTerm> terms = randomTerms();
    long lhs = 0;
    for (const LinearTerm& t : terms) lhs += t.coeff * hidden[t.var];
    if (coin(rng) == 0)
      p.rows.push_back({terms, RowSense::kEqual, lhs});
    else
      p.rows.push_back({terms, RowSense::kGreaterEqual, lhs - coin(rng)});
  }
  std::uniform_int_distribution<int> tenths(0, 35);
  std::vector<double> target(p.numVars);
  for (double& t : target) t = 0.1 * tenths(rng);
  const double lambdas[] = {0.001, 0.1, 1.0};
  addArcObjective(p, target, lambdas[coin(rng) + coin(rng)]);
  std::uniform_int_distribution<int> numForms(0, 3);
  const int forms = numForms(rng);
  const double weights[] = {0.5, 1.0, 2.0};
  for (int k = 0; k < forms; ++k)
    p.objective.push_back({randomTerms(), 0.1 * tenths(rng), weights[coin(rng) + coin(rng)]});
  return p;
}

SolveResult run(const std::string& solver, const IntegerProgram& p, SolveOptions options = {}) {
  options.timeLimitSeconds = 60;
  if (solver == "isp") return flexhex::solve::makeIspSolver()->solve(p, options);
  if (solver == "exact") return flexhex::solve::makeExactSolver()->solve(p, options);
  return flexhex::solve::makeBruteForceSolver(4)->solve(p, options);
}

/// Brute force, exact (full and lazy secants) and ISP agree as far as they should.
void compareAll(const IntegerProgram& p, const std::string& label) {
  SCOPED_TRACE(label);
  const SolveResult brute = run("brute", p);
  const SolveResult exact = run("exact", p);
  ExactOptions lazyOptions;
  lazyOptions.fullSecantLimit = 0;
  const SolveResult lazy = flexhex::solve::makeExactSolver(lazyOptions)->solve(p, {});
  // A warm incumbent (ISP runs to its end first): narrow form ranges.
  lazyOptions.heuristicTimeFraction = 0.5;
  const SolveResult warm = flexhex::solve::makeExactSolver(lazyOptions)->solve(p, {});
  const SolveResult isp = run("isp", p);
  ASSERT_EQ(brute.status, SolveStatus::kOptimal) << brute.message;
  ASSERT_EQ(exact.status, SolveStatus::kOptimal) << exact.message;
  ASSERT_EQ(lazy.status, SolveStatus::kOptimal) << lazy.message;
  ASSERT_EQ(warm.status, SolveStatus::kOptimal) << warm.message;
  ASSERT_EQ(isp.status, SolveStatus::kFeasible) << isp.message;
  EXPECT_EQ(firstViolation(p, exact.x), "");
  EXPECT_EQ(firstViolation(p, lazy.x), "");
  EXPECT_EQ(firstViolation(p, isp.x), "");
  EXPECT_NEAR(exact.objective, brute.objective, kExactTolerance) << exact.message;
  EXPECT_NEAR(lazy.objective, brute.objective, kExactTolerance) << lazy.message;
  EXPECT_NEAR(warm.objective, brute.objective, kExactTolerance) << warm.message;
  EXPECT_DOUBLE_EQ(exact.objective, evaluate(p, exact.x));
  EXPECT_LE(exact.lowerBound, exact.objective + kExactTolerance);
  EXPECT_GE(exact.lowerBound, exact.objective - 1e-6 * (1 + exact.objective));
  EXPECT_GE(isp.objective, exact.objective - kExactTolerance);
  EXPECT_TRUE(std::isinf(isp.lowerBound) && isp.lowerBound < 0);
}

}  // namespace

TEST(SolveCompare, ChainOfArcsHasKnownOptimum) {
  const IntegerProgram p = chainProgram();
  compareAll(p, "chain");
  const SolveResult exact = run("exact", p);
  EXPECT_EQ(exact.x, (std::vector<long>{0, 2, 2, 0}));
  EXPECT_NEAR(exact.objective, 0.42, 1e-12);
  // ISP reaches the optimum here (Σ (x − ℓ)² with consistency is its home ground).
  EXPECT_NEAR(run("isp", p).objective, 0.42, 1e-12);
}

TEST(SolveCompare, PatchGridConsistency) {
  const IntegerProgram p = patchGridProgram();
  compareAll(p, "2x2 patches");
  const SolveResult exact = run("exact", p);
  // Consistency: each column of u-arcs and each row of v-arcs has one common length.
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(exact.x[i], exact.x[2 + i]);
    EXPECT_EQ(exact.x[2 + i], exact.x[4 + i]);
    EXPECT_EQ(exact.x[6 + i], exact.x[8 + i]);
    EXPECT_EQ(exact.x[8 + i], exact.x[10 + i]);
  }
  EXPECT_GE(exact.x[0] + exact.x[1], 1);
}

TEST(SolveCompare, NonSeparableFormNeedsPairMove) {
  const IntegerProgram p = nonSeparableProgram();
  compareAll(p, "non-separable");
  const double optimum = 0.09 + 0.001 * (0.16 + 0.49);
  EXPECT_NEAR(run("exact", p).objective, optimum, 1e-12);

  SolveOptions fromOneZero;
  fromOneZero.warmStart = {1, 0};
  const SolveResult withPairs = flexhex::solve::makeIspSolver()->solve(p, fromOneZero);
  EXPECT_EQ(withPairs.x, (std::vector<long>{0, 1})) << withPairs.message;
  IspOptions noPairs;
  noPairs.pairMoves = false;
  const SolveResult without = flexhex::solve::makeIspSolver(noPairs)->solve(p, fromOneZero);
  EXPECT_EQ(without.x, (std::vector<long>{1, 0})) << "single steps cannot leave (1, 0)";
}

TEST(SolveCompare, RandomProgramsExactMatchesBruteForce) {
  std::mt19937 rng(20240611);
  int ispOptimal = 0;
  constexpr int kPrograms = 40;
  for (int trial = 0; trial < kPrograms; ++trial) {
    const IntegerProgram p = randomProgram(rng);
    compareAll(p, "random program " + std::to_string(trial));
    const SolveResult isp = run("isp", p), brute = run("brute", p);
    ispOptimal += std::abs(isp.objective - brute.objective) <= kExactTolerance ? 1 : 0;
  }
  // Not a contract, a regression guard on ISP quality: it is optimal on most toys.
  EXPECT_GE(ispOptimal, kPrograms / 2);
}

TEST(SolveCompare, InfeasibleProgramsAreReportedByAllSolvers) {
  // LP-infeasible: x0 + x1 = 1 and x0 + x1 ≥ 2.
  IntegerProgram lp;
  lp.numVars = 2;
  lp.upper = {3, 3};
  lp.rows.push_back({{{0, 1}, {1, 1}}, RowSense::kEqual, 1});
  lp.rows.push_back({{{0, 1}, {1, 1}}, RowSense::kGreaterEqual, 2});
  addArcObjective(lp, {0.5, 0.5}, 1.0);
  // LP-feasible but integer-infeasible (parity): 2 x0 − 2 x1 = 1; the repair LP is fractional
  // and the Cbc fallback proves infeasibility.
  IntegerProgram parity;
  parity.numVars = 2;
  parity.upper = {3, 3};
  parity.rows.push_back({{{0, 2}, {1, -2}}, RowSense::kEqual, 1});
  addArcObjective(parity, {1.0, 0.5}, 1.0);
  for (const IntegerProgram* p : {&lp, &parity}) {
    for (const char* solver : {"brute", "exact", "isp"}) {
      const SolveResult r = run(solver, *p);
      EXPECT_EQ(r.status, SolveStatus::kInfeasible) << solver << ": " << r.message;
      EXPECT_TRUE(r.x.empty());
    }
  }
}

TEST(SolveCompare, IspRepairsWarmStartsThatViolateRows) {
  const IntegerProgram chain = chainProgram();
  const IntegerProgram grid = patchGridProgram();
  const std::pair<const IntegerProgram*, std::vector<long>> cases[] = {
      {&chain, {3, 0, 0, 1}},  // a + b ≠ c, a ≠ d, c < 1
      {&chain, {9, 9, 9, 9}},  // out of bounds too: clamped first
      {&grid, std::vector<long>(12, 0)},
      {&grid, {2, 0, 1, 1, 0, 2, 1, 0, 2, 0, 1, 1}},
  };
  for (const auto& [p, start] : cases) {
    SolveOptions options;
    options.warmStart = start;
    const SolveResult r = flexhex::solve::makeIspSolver()->solve(*p, options);
    ASSERT_EQ(r.status, SolveStatus::kFeasible) << r.message;
    EXPECT_EQ(firstViolation(*p, r.x), "") << r.message;
    EXPECT_NE(r.message.find("repaired"), std::string::npos) << r.message;
    EXPECT_GE(r.lpSolves, 1u);
  }
}

TEST(SolveCompare, IspRepairUsesMipWhenLpStepIsFractional) {
  // 2 x0 + x1 = 3 from 0 with equal step weights: the L1-minimal LP step is x0 = 3/2, and
  // rounding it breaks the row; the Cbc fallback finds the integer step (1, 1).
  IntegerProgram p;
  p.numVars = 2;
  p.upper = {5, 5};
  p.rows.push_back({{{0, 2}, {1, 1}}, RowSense::kEqual, 3});
  addArcObjective(p, {0.2, 0.2}, 1.0);
  const SolveResult r = flexhex::solve::makeIspSolver()->solve(p, {});
  ASSERT_EQ(r.status, SolveStatus::kFeasible) << r.message;
  EXPECT_NE(r.message.find("repaired by MIP"), std::string::npos) << r.message;
  EXPECT_GE(r.mipSolves, 1u);
  EXPECT_EQ(r.x, (std::vector<long>{1, 1}));
  EXPECT_NEAR(r.objective, run("brute", p).objective, kExactTolerance);
}

TEST(SolveCompare, ZeroTimeLimitStillReturnsAFeasiblePoint) {
  const IntegerProgram p = patchGridProgram();
  SolveOptions options;
  options.timeLimitSeconds = 0;
  const SolveResult isp = flexhex::solve::makeIspSolver()->solve(p, options);
  ASSERT_EQ(isp.status, SolveStatus::kFeasible) << isp.message;
  EXPECT_EQ(firstViolation(p, isp.x), "");
  EXPECT_NE(isp.message.find("time limit"), std::string::npos) << isp.message;
  const SolveResult exact = flexhex::solve::makeExactSolver()->solve(p, options);
  ASSERT_EQ(exact.status, SolveStatus::kFeasible) << exact.message;
  EXPECT_EQ(firstViolation(p, exact.x), "");
}

TEST(SolveCompare, ExactBoundsFormsWithoutUpperBounds) {
  // No upper bounds at all: the form ranges come only from the incumbent's value.
  IntegerProgram p = chainProgram();
  p.upper.clear();
  p.objective.push_back({{{1, 1}, {2, 1}}, 7.5, 0.01});
  const SolveResult exact = run("exact", p);
  ASSERT_EQ(exact.status, SolveStatus::kOptimal) << exact.message;
  // The optimum lies inside [0, 4]^4, so brute force over that box must agree.
  IntegerProgram boxed = p;
  boxed.upper = std::vector<long>(4, 4);
  EXPECT_NEAR(exact.objective, run("brute", boxed).objective, kExactTolerance);
}

TEST(SolveCompare, DegenerateProgramsAreHandled) {
  // No variables; a constant objective 2·(0 − 1.5)².
  IntegerProgram none;
  none.objective.push_back({{}, 1.5, 2.0});
  // Rows only, no objective: any feasible point is optimal (value 0).
  IntegerProgram rowsOnly;
  rowsOnly.numVars = 3;
  rowsOnly.upper = {2, 2, 2};
  rowsOnly.rows.push_back({{{0, 1}, {1, 1}, {2, -1}}, RowSense::kEqual, 0});
  rowsOnly.rows.push_back({{{2, 1}}, RowSense::kGreaterEqual, 1});
  // Terms that cancel or have coefficient 0, and a variable in no row or form.
  IntegerProgram cancelling;
  cancelling.numVars = 3;
  cancelling.upper = {3, 3, 3};
  cancelling.objective.push_back({{{0, 1}, {0, -1}, {1, 0}}, 0.7, 1.0});
  cancelling.objective.push_back({{{0, 2}, {1, 1}}, 4.2, 1.0});
  cancelling.rows.push_back({{{1, 1}, {1, 1}}, RowSense::kGreaterEqual, 3});
  const std::pair<const IntegerProgram*, double> cases[] = {
      {&none, 4.5}, {&rowsOnly, 0.0}, {&cancelling, 0.49 + 0.04}};
  for (const auto& [p, optimum] : cases) {
    for (const char* solver : {"brute", "exact", "isp"}) {
      const SolveResult r = run(solver, *p);
      ASSERT_TRUE(r.status == SolveStatus::kOptimal || r.status == SolveStatus::kFeasible)
          << solver << ": " << r.message;
      EXPECT_EQ(firstViolation(*p, r.x), "") << solver;
      EXPECT_NEAR(r.objective, optimum, kExactTolerance) << solver << ": " << r.message;
    }
  }
}
