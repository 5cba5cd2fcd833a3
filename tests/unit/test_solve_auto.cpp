#include <gtest/gtest.h>

#include "flexhex/solve/auto_solver.hpp"

namespace {

using namespace flexhex::solve;

TEST(SolveAuto, ProvesOptimalityLikeTheExactSolver) {
  // a + b = c, c ≥ 1, targets 0.4, 0.4, 0.9: optimum a + b = c = 1.
  IntegerProgram p;
  p.numVars = 3;
  p.rows.push_back({{{0, 1}, {1, 1}, {2, -1}}, RowSense::kEqual, 0});
  p.rows.push_back({{{2, 1}}, RowSense::kGreaterEqual, 1});
  p.objective = {{{{0, 1}}, 0.4, 1}, {{{1, 1}}, 0.4, 1}, {{{2, 1}}, 0.9, 1}};
  p.varTarget = {0.4, 0.4, 0.9};
  const SolveResult a = makeAutoSolver()->solve(p, {});
  const SolveResult b = makeBruteForceSolver()->solve(p, {});
  ASSERT_EQ(a.status, SolveStatus::kOptimal);
  EXPECT_NEAR(a.objective, b.objective, 1e-9);
  EXPECT_TRUE(isFeasible(p, a.x));
  EXPECT_EQ(makeAutoSolver()->name(), "auto");
}

TEST(SolveAuto, ReportsInfeasibility) {
  IntegerProgram p;
  p.numVars = 2;
  p.rows.push_back({{{0, 2}, {1, -2}}, RowSense::kEqual, 1});  // parity: no integer point
  p.objective = {{{{0, 1}}, 0, 1}};
  p.upper = {10, 10};  // quantization programs are bounded too (by the objective's ranges)
  SolveOptions o;
  o.timeLimitSeconds = 20;
  EXPECT_EQ(makeAutoSolver()->solve(p, o).status, SolveStatus::kInfeasible);
}

}  // namespace
