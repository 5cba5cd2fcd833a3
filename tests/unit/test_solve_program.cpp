// IntegerProgram basics: validation, evaluation, feasibility, the objective matrix, and the
// brute-force solver's contract.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flexhex/core/error.hpp"
#include "flexhex/solve/integer_program.hpp"
#include "flexhex/solve/solver.hpp"

#if __has_include(<Eigen/SparseCore>)
#include <Eigen/Eigenvalues>

#include "flexhex/solve/detail/objective_matrix.hpp"
#define FLEXHEX_TEST_HAS_EIGEN 1
#endif

using flexhex::core::Error;
using flexhex::core::ErrorCode;
using flexhex::solve::evaluate;
using flexhex::solve::firstViolation;
using flexhex::solve::IntegerProgram;
using flexhex::solve::isFeasible;
using flexhex::solve::LinearRow;
using flexhex::solve::RowSense;
using flexhex::solve::SolveOptions;
using flexhex::solve::SolveStatus;
using flexhex::solve::SquaredForm;

namespace {

/// a + b = c, a = d, c >= 1 over four arcs; objective Σ (x − ℓ)² with ℓ = (0.4, 1.7, 2.1, 0.4)
/// plus a non-separable (a + b − 1.3)².
IntegerProgram chainProgram() {
  IntegerProgram p;
  p.numVars = 4;
  p.rows.push_back({{{0, 1}, {1, 1}, {2, -1}}, RowSense::kEqual, 0});
  p.rows.push_back({{{0, 1}, {3, -1}}, RowSense::kEqual, 0});
  p.rows.push_back({{{2, 1}}, RowSense::kGreaterEqual, 1});
  p.varTarget = {0.4, 1.7, 2.1, 0.4};
  for (std::uint32_t i = 0; i < 4; ++i) p.objective.push_back({{{i, 1}}, p.varTarget[i], 1.0});
  p.objective.push_back({{{0, 1}, {1, 1}}, 1.3, 0.5});
  return p;
}

void expectInvalidArgument(const auto& call) {
  try {
    call();
    ADD_FAILURE() << "expected core::Error(kInvalidArgument)";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument) << e.what();
  }
}

}  // namespace

TEST(SolveProgram, EvaluateSumsWeightedSquaresOfIntegerForms) {
  const IntegerProgram p = chainProgram();
  // x = (0, 2, 2, 0): 0.16 + 0.09 + 0.01 + 0.16 + 0.5·0.49.
  EXPECT_NEAR(evaluate(p, {0, 2, 2, 0}), 0.42 + 0.245, 1e-12);
  EXPECT_NEAR(evaluate(p, {1, 1, 2, 1}), 0.36 + 0.49 + 0.01 + 0.36 + 0.5 * 0.49, 1e-12);
  // Repeated variables in one form add up: (x0 + x0 − 1)² at x0 = 2 is 9.
  IntegerProgram q;
  q.numVars = 1;
  q.objective.push_back({{{0, 1}, {0, 1}}, 1.0, 2.0});
  EXPECT_DOUBLE_EQ(evaluate(q, {2}), 18.0);
}

TEST(SolveProgram, FirstViolationNamesRowOrBound) {
  IntegerProgram p = chainProgram();
  EXPECT_EQ(firstViolation(p, {0, 2, 2, 0}), "");
  EXPECT_TRUE(isFeasible(p, {1, 1, 2, 1}));
  EXPECT_NE(firstViolation(p, {0, 1, 2, 0}).find("row 0"), std::string::npos);
  EXPECT_NE(firstViolation(p, {1, 1, 2, 0}).find("row 1"), std::string::npos);
  EXPECT_NE(firstViolation(p, {0, 0, 0, 0}).find("row 2"), std::string::npos);
  EXPECT_NE(firstViolation(p, {-1, 3, 2, -1}).find("x[0]"), std::string::npos);
  p.upper = {5, 5, 1, 5};
  EXPECT_NE(firstViolation(p, {0, 2, 2, 0}).find("upper"), std::string::npos);
  // A row without terms holds iff 0 (=|>=) rhs.
  IntegerProgram empty;
  empty.numVars = 1;
  empty.rows.push_back({{}, RowSense::kGreaterEqual, 0});
  EXPECT_TRUE(isFeasible(empty, {3}));
  empty.rows.push_back({{}, RowSense::kEqual, 1});
  EXPECT_FALSE(isFeasible(empty, {3}));
}

TEST(SolveProgram, MalformedProgramsAndPointsThrowInvalidArgument) {
  const IntegerProgram good = chainProgram();
  expectInvalidArgument([&] { (void)evaluate(good, {1, 2}); });
  expectInvalidArgument([&] { (void)firstViolation(good, {1, 2, 3, 4, 5}); });
  IntegerProgram p = good;
  p.rows[0].terms.push_back({7, 1});
  expectInvalidArgument([&] { flexhex::solve::validate(p); });
  p = good;
  p.objective[0].weight = 0;
  expectInvalidArgument([&] { flexhex::solve::validate(p); });
  p = good;
  p.objective[0].target = std::nan("");
  expectInvalidArgument([&] { flexhex::solve::validate(p); });
  p = good;
  p.upper = {1, 2};
  expectInvalidArgument([&] { flexhex::solve::validate(p); });
  p = good;
  p.varTarget.pop_back();
  expectInvalidArgument([&] { flexhex::solve::validate(p); });
  p = good;
  expectInvalidArgument([&] {
    SolveOptions options;
    options.warmStart = {1, 2, 3};
    (void)flexhex::solve::makeIspSolver()->solve(p, options);
  });
  EXPECT_NO_THROW(flexhex::solve::validate(good));
}

TEST(SolveProgram, BruteForceFindsKnownOptimumAndRefusesHugeBoxes) {
  IntegerProgram p = chainProgram();
  p.objective.pop_back();  // only Σ (x − ℓ)²: optimum (0, 2, 2, 0) with value 0.42
  p.upper = {4, 4, 4, 4};
  const auto result = flexhex::solve::makeBruteForceSolver(4)->solve(p, {});
  EXPECT_EQ(result.status, SolveStatus::kOptimal);
  EXPECT_EQ(result.x, (std::vector<long>{0, 2, 2, 0}));
  EXPECT_NEAR(result.objective, 0.42, 1e-12);
  EXPECT_EQ(result.lowerBound, result.objective);

  // Without upper bounds the box [0, 4]^n does not cover the domain: no optimality claim.
  p.upper.clear();
  EXPECT_EQ(flexhex::solve::makeBruteForceSolver(4)->solve(p, {}).status, SolveStatus::kFeasible);

  IntegerProgram big;
  big.numVars = 30;
  expectInvalidArgument([&] { (void)flexhex::solve::makeBruteForceSolver(4)->solve(big, {}); });
  expectInvalidArgument([] { (void)flexhex::solve::makeBruteForceSolver(-1); });
}

TEST(SolveProgram, StatusNamesAreStable) {
  EXPECT_EQ(flexhex::solve::toString(SolveStatus::kOptimal), "optimal");
  EXPECT_EQ(flexhex::solve::toString(SolveStatus::kFeasible), "feasible");
  EXPECT_EQ(flexhex::solve::toString(SolveStatus::kInfeasible), "infeasible");
  EXPECT_EQ(flexhex::solve::toString(SolveStatus::kFailed), "failed");
  EXPECT_EQ(flexhex::solve::toString(RowSense::kGreaterEqual), ">=");
}

#ifdef FLEXHEX_TEST_HAS_EIGEN
TEST(SolveProgram, ObjectiveMatrixReproducesEvaluateAndIsPsd) {
  IntegerProgram p = chainProgram();
  p.objective.push_back({{{1, 2}, {2, -1}, {3, 1}}, -0.7, 3.0});
  const auto m = flexhex::solve::objectiveMatrix(p);
  ASSERT_EQ(m.quadratic.rows(), 4);
  ASSERT_EQ(m.quadratic.cols(), 4);
  const Eigen::MatrixXd dense(m.quadratic);
  EXPECT_LT((dense - dense.transpose()).norm(), 1e-12);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(dense);
  EXPECT_GE(eigen.eigenvalues().minCoeff(), -1e-12);
  std::mt19937 rng(7);
  std::uniform_int_distribution<long> value(0, 5);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<long> x(4);
    Eigen::VectorXd v(4);
    for (int i = 0; i < 4; ++i)
      v[i] = static_cast<double>(x[static_cast<std::size_t>(i)] = value(rng));
    const double viaMatrix = v.dot(m.quadratic * v) + m.linear.dot(v) + m.constant;
    EXPECT_NEAR(viaMatrix, evaluate(p, x), 1e-9);
  }
}
#else
TEST(SolveProgram, ObjectiveMatrixReproducesEvaluateAndIsPsd) {
  GTEST_SKIP() << "Eigen is not in the test include path (it is a PRIVATE dependency of flexhex)";
}
#endif
