#include "flexhex/solve/auto_solver.hpp"

#include <algorithm>

#include "flexhex/core/format.hpp"
#include "flexhex/core/stopwatch.hpp"

namespace flexhex::solve {
namespace {

class AutoSolver final : public Solver {
 public:
  explicit AutoSolver(const AutoOptions& o) : options_(o) {}
  [[nodiscard]] std::string name() const override { return "auto"; }

  SolveResult solve(const IntegerProgram& program, const SolveOptions& options) override {
    core::Stopwatch watch;
    SolveOptions exactOptions = options;
    exactOptions.timeLimitSeconds = std::min(options.timeLimitSeconds, options_.exactSeconds);
    SolveResult exact = makeExactSolver(options_.exact)->solve(program, exactOptions);
    if (exact.status == SolveStatus::kOptimal || exact.status == SolveStatus::kInfeasible) {
      exact.message = "exact: " + exact.message;
      exact.seconds = watch.seconds();
      return exact;
    }
    // No proof in time: let the pump improve the best point found (or start over).
    SolveOptions ispOptions = options;
    ispOptions.timeLimitSeconds = std::max(1.0, options.timeLimitSeconds - watch.seconds());
    if (exact.status == SolveStatus::kFeasible) ispOptions.warmStart = exact.x;
    SolveResult isp = makeIspSolver(options_.isp)->solve(program, ispOptions);
    SolveResult& best = (exact.status == SolveStatus::kFeasible &&
                         (isp.status != SolveStatus::kFeasible || exact.objective <= isp.objective))
                            ? exact
                            : isp;
    best.lowerBound = exact.lowerBound;
    best.lpSolves = exact.lpSolves + isp.lpSolves;
    best.mipSolves = exact.mipSolves + isp.mipSolves;
    best.message = "exact (no proof within " + core::formatNumber(exactOptions.timeLimitSeconds) +
                   " s): " + exact.message + "; isp: " + isp.message;
    best.seconds = watch.seconds();
    return std::move(best);
  }

 private:
  AutoOptions options_;
};

}  // namespace

std::unique_ptr<Solver> makeAutoSolver(const AutoOptions& options) {
  return std::make_unique<AutoSolver>(options);
}

}  // namespace flexhex::solve
