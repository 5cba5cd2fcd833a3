#include "flexhex/solve/solver.hpp"

namespace flexhex::solve {

std::string_view toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kOptimal:
      return "optimal";
    case SolveStatus::kFeasible:
      return "feasible";
    case SolveStatus::kInfeasible:
      return "infeasible";
    case SolveStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

}  // namespace flexhex::solve
