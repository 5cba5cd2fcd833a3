#include "coin_mip.hpp"

#include <cmath>
#include <limits>

#include "CbcModel.hpp"
#include "CbcStrategy.hpp"
#include "CoinFinite.hpp"
#include "CoinPackedMatrix.hpp"
#include "OsiClpSolverInterface.hpp"

namespace flexhex::solve::detail {
namespace {

double toCoin(double value) {
  if (value == std::numeric_limits<double>::infinity()) return COIN_DBL_MAX;
  if (value == -std::numeric_limits<double>::infinity()) return -COIN_DBL_MAX;
  return value;
}

std::vector<double> toCoin(const std::vector<double>& values) {
  std::vector<double> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = toCoin(values[i]);
  return out;
}

}  // namespace

int MipProblem::addColumn(double lower, double upper, double cost, bool integer) {
  colLower.push_back(lower);
  colUpper.push_back(upper);
  objective.push_back(cost);
  isInteger.push_back(integer ? 1 : 0);
  return numCols() - 1;
}

int MipProblem::addRow(const std::vector<std::pair<int, double>>& entries, double lower,
                       double upper) {
  const int row = numRows();
  for (const auto& [col, value] : entries) {
    entryRow.push_back(row);
    entryCol.push_back(col);
    entryValue.push_back(value);
  }
  rowLower.push_back(lower);
  rowUpper.push_back(upper);
  return row;
}

MipOutcome solveMip(const MipProblem& problem, const MipSettings& settings) {
  MipOutcome out;
  QuietMessageHandler handler;
  CoinPackedMatrix matrix(false, problem.entryRow.data(), problem.entryCol.data(),
                          problem.entryValue.data(),
                          static_cast<CoinBigIndex>(problem.entryValue.size()));
  matrix.setDimensions(problem.numRows(), problem.numCols());

  OsiClpSolverInterface solver;
  solver.passInMessageHandler(&handler);
  solver.setHintParam(OsiDoReducePrint, true, OsiHintTry);
  const std::vector<double> colLower = toCoin(problem.colLower),
                            colUpper = toCoin(problem.colUpper);
  const std::vector<double> rowLower = toCoin(problem.rowLower),
                            rowUpper = toCoin(problem.rowUpper);
  solver.loadProblem(matrix, colLower.data(), colUpper.data(), problem.objective.data(),
                     rowLower.data(), rowUpper.data());
  for (int c = 0; c < problem.numCols(); ++c)
    if (problem.isInteger[static_cast<std::size_t>(c)] != 0) solver.setInteger(c);

  CbcModel model(solver);
  model.passInMessageHandler(&handler);
  model.setLogLevel(0);
  CbcStrategyDefault strategy(1, 5, 0, 0);
  model.setStrategy(strategy);
  model.setUseElapsedTime(true);  // SolveOptions::timeLimitSeconds is wall-clock
  model.setMaximumSeconds(std::max(settings.seconds, 0.01));
  model.setAllowableGap(settings.absoluteGap);
  model.setAllowableFractionGap(0.0);
  model.setCutoffIncrement(settings.absoluteGap);
  if (!settings.start.empty() && static_cast<int>(settings.start.size()) == problem.numCols()) {
    double value = 0;
    for (int c = 0; c < problem.numCols(); ++c)
      value += problem.objective[static_cast<std::size_t>(c)] *
               settings.start[static_cast<std::size_t>(c)];
    model.setBestSolution(settings.start.data(), problem.numCols(), value, true);
  }
  model.branchAndBound();

  out.bound = model.getBestPossibleObjValue();
  if (const double* best = model.bestSolution(); best != nullptr) {
    out.x.assign(best, best + problem.numCols());
    out.objective = model.getObjValue();
  }
  if (model.isProvenInfeasible() && out.x.empty()) {
    out.status = MipStatus::kInfeasible;
  } else if (model.isProvenOptimal() && !out.x.empty()) {
    out.status = MipStatus::kOptimal;
  } else if (model.isAbandoned()) {
    out.status = MipStatus::kFailed;
  } else {
    out.status = out.x.empty() ? MipStatus::kNoSolution : MipStatus::kFeasible;
  }
  return out;
}

}  // namespace flexhex::solve::detail
