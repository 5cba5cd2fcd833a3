#pragma once
/// Internal: a plain MIP model (arrays, infinite bounds as ±∞) and one Cbc branch-and-cut
/// solve of it, silent (all COIN-OR output goes to a discarding message handler).

#include <cstddef>
#include <utility>
#include <vector>

#include "CoinMessageHandler.hpp"

namespace flexhex::solve::detail {

/// A CoinMessageHandler that formats nothing and prints nothing.
class QuietMessageHandler : public CoinMessageHandler {
 public:
  QuietMessageHandler() { setLogLevel(0); }
  int print() override { return 0; }
};

struct MipProblem {
  std::vector<double> colLower, colUpper, objective;
  std::vector<char> isInteger;
  std::vector<double> rowLower, rowUpper;
  // Row-wise sparse matrix as triplets.
  std::vector<int> entryRow, entryCol;
  std::vector<double> entryValue;

  [[nodiscard]] int numCols() const { return static_cast<int>(colLower.size()); }
  [[nodiscard]] int numRows() const { return static_cast<int>(rowLower.size()); }
  /// Returns the new column's index.
  int addColumn(double lower, double upper, double cost, bool integer);
  /// lower ≤ Σ value·x[col] ≤ upper; returns the new row's index.
  int addRow(const std::vector<std::pair<int, double>>& entries, double lower, double upper);
};

enum class MipStatus {
  kOptimal,     ///< Cbc proved optimality (within the gaps set in solveMip)
  kFeasible,    ///< stopped (time limit) with a solution
  kInfeasible,  ///< Cbc proved infeasibility
  kNoSolution,  ///< stopped (time limit) without a solution
  kFailed,      ///< abandoned (numerical trouble)
};

struct MipOutcome {
  MipStatus status = MipStatus::kFailed;
  std::vector<double> x;  ///< best solution, empty if none
  double objective = 0;
  double bound = 0;  ///< Cbc's best possible objective value
};

struct MipSettings {
  double seconds = 60;
  /// Absolute optimality gap (Cbc also uses it as cutoff increment); relative gap is 0.
  double absoluteGap = 1e-10;
  /// A feasible solution to start from (numCols entries) or empty.
  std::vector<double> start;
};

/// One Cbc run (default strategy: root cuts, strong branching, heuristics; no preprocessing,
/// so the start solution and column indices are kept). Never throws for solver trouble; it
/// reports kFailed.
MipOutcome solveMip(const MipProblem& problem, const MipSettings& settings);

}  // namespace flexhex::solve::detail
