#pragma once
/// "auto": the exact solver within a share of the time budget, the integer-sheet pump from its
/// best point (or from scratch) when that does not settle it. On the shared samples the exact
/// MILP proves optimality in ~1 s even at 10⁶ target hexes, faster than the pump's descent;
/// the pump remains the fallback for programs too large for Cbc.

#include "flexhex/solve/exact_solver.hpp"
#include "flexhex/solve/isp_solver.hpp"
#include "flexhex/solve/solver.hpp"

namespace flexhex::solve {

struct AutoOptions {
  /// Seconds given to the exact solver (capped by the solve's own limit).
  double exactSeconds = 30;
  /// The two solvers' own options.
  ExactOptions exact;
  IspOptions isp;
};

std::unique_ptr<Solver> makeAutoSolver(const AutoOptions& options = {});

}  // namespace flexhex::solve
