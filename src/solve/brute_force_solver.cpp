#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "flexhex/core/error.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/solve/solver.hpp"
#include "normalized_program.hpp"
#include "objective_state.hpp"

namespace flexhex::solve {
namespace {

/// Largest box enumerated (2^24 points, about a second for small programs).
constexpr double kMaxPoints = 16777216.0;

class BruteForceSolver final : public Solver {
 public:
  explicit BruteForceSolver(long maxValue) : maxValue_(maxValue) {
    if (maxValue < 0)
      throw core::Error(core::ErrorCode::kInvalidArgument,
                        "brute: maxValue must be >= 0, got " + std::to_string(maxValue));
  }

  [[nodiscard]] std::string name() const override { return "brute"; }

  SolveResult solve(const IntegerProgram& program, const SolveOptions& options) override {
    const core::Stopwatch clock;
    const detail::NormalizedProgram p = detail::normalize(program);
    const std::size_t n = p.numVars;
    std::vector<long> top(n);
    bool coversDomain = true;
    double points = 1;
    for (std::size_t i = 0; i < n; ++i) {
      top[i] = std::min(p.upper[i], maxValue_);
      coversDomain = coversDomain && p.upper[i] <= maxValue_;
      points *= static_cast<double>(top[i] + 1);
    }
    if (points > kMaxPoints)
      throw core::Error(core::ErrorCode::kInvalidArgument,
                        "brute: box has " + std::to_string(points) + " points (limit 2^24)");

    SolveResult result;
    result.lowerBound = -std::numeric_limits<double>::infinity();
    result.objective = std::numeric_limits<double>::infinity();
    std::vector<long> x(n, 0);
    std::size_t visited = 0;
    bool timedOut = false, found = false;
    while (true) {
      if (detail::satisfies(p, x)) {
        double value = 0;
        for (const detail::Form& form : p.forms) {
          const double r = static_cast<double>(detail::activity(form.terms, x)) - form.target;
          value += form.weight * r * r;
        }
        if (!found || value < result.objective) result.objective = value, result.x = x;
        found = true;
      }
      ++visited;
      if ((visited & 0xFFFF) == 0 && clock.seconds() > options.timeLimitSeconds) {
        timedOut = true;
        break;
      }
      // Odometer increment over the box.
      std::size_t i = 0;
      while (i < n && x[i] == top[i]) x[i++] = 0;
      if (i == n) break;
      ++x[i];
    }

    const bool complete = coversDomain && !timedOut;
    if (!found) {
      result.status = complete ? SolveStatus::kInfeasible : SolveStatus::kFailed;
      if (complete) result.lowerBound = std::numeric_limits<double>::infinity();
    } else {
      result.status = complete ? SolveStatus::kOptimal : SolveStatus::kFeasible;
      result.objective = evaluate(program, result.x);
      if (complete) result.lowerBound = result.objective;
    }
    result.message =
        "brute: " + std::to_string(visited) + " points" + (timedOut ? " (time limit)" : "") +
        (coversDomain ? ""
                      : ", box [0," + std::to_string(maxValue_) + "] does not cover all bounds");
    result.seconds = clock.seconds();
    return result;
  }

 private:
  long maxValue_;
};

}  // namespace

std::unique_ptr<Solver> makeBruteForceSolver(long maxValue) {
  return std::make_unique<BruteForceSolver>(maxValue);
}

}  // namespace flexhex::solve
