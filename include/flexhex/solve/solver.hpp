#pragma once
/// Solvers for IntegerProgram behind one interface (DESIGN §3.4 "Solvers"):
///   "isp"   integer-sheet pump, greedy LP-step descent (paper App. A) — fast heuristic;
///   "exact" exact MILP reformulation solved by Cbc — proves optimality or reports the gap;
///   "brute" enumeration of a small box — for tests on toy programs.
/// Solvers never print; they throw core::Error(kInvalidArgument) for malformed programs or
/// options (see validate()) and report everything else through SolveResult.

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "flexhex/solve/integer_program.hpp"

namespace flexhex::solve {

enum class SolveStatus {
  kOptimal,     ///< x is feasible and proven optimal (up to LP tolerances, ~1e-9 relative)
  kFeasible,    ///< x is feasible, no optimality proof (time limit or heuristic)
  kInfeasible,  ///< proven: no integer point satisfies rows and bounds
  kFailed,      ///< no feasible point found and no infeasibility proof (time limit, LP trouble)
};

std::string_view toString(SolveStatus status);

struct SolveOptions {
  /// Wall-clock budget of the whole solve(). Solvers check it between LPs/MIPs and pass the
  /// remainder to Clp/Cbc, so a solve may overrun it by about one LP.
  double timeLimitSeconds = 600;
  /// Starting point (empty: solver's default). Must have numVars entries if given; values are
  /// clamped to the bounds; it may violate rows (ISP repairs it first).
  std::vector<long> warmStart;
};

struct SolveResult {
  SolveStatus status = SolveStatus::kFailed;
  /// The best point found: feasible if status is kOptimal/kFeasible, empty otherwise.
  std::vector<long> x;
  /// evaluate(program, x); +∞ if x is empty.
  double objective = 0;
  /// Proven lower bound on the optimum; −∞ if unknown, +∞ if infeasible.
  double lowerBound = 0;
  double seconds = 0;
  /// LPs (Clp) and MIPs (Cbc) solved.
  std::size_t lpSolves = 0;
  std::size_t mipSolves = 0;
  /// Human-readable summary (what was done, why it stopped).
  std::string message;
};

class Solver {
 public:
  virtual ~Solver() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// Solve `program` (validated first). Not tested for concurrent use: call from one thread.
  virtual SolveResult solve(const IntegerProgram& program, const SolveOptions& options) = 0;
};

/// Integer-sheet pump with default IspOptions (isp_solver.hpp); name "isp".
std::unique_ptr<Solver> makeIspSolver();
/// Exact MILP reformulation with default ExactOptions (exact_solver.hpp); name "exact".
std::unique_ptr<Solver> makeExactSolver();
/// Enumeration of the box [0, min(upper_i, maxValue)]; name "brute", toys only. Status kOptimal
/// / kInfeasible only if the box contains every bounded point (all upper_i ≤ maxValue), else
/// kFeasible / kFailed. solve() throws core::Error(kInvalidArgument) if the box has more than
/// 2^24 points.
std::unique_ptr<Solver> makeBruteForceSolver(long maxValue = 4);

}  // namespace flexhex::solve
