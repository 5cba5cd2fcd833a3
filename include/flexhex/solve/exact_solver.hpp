#pragma once
/// Exact solver: the integer quadratic program rewritten as an equivalent MILP, solved by Cbc.
///
/// Why it is exact. For integer x every form value y_k = Σ coeff·x is an integer. On the
/// integers the parabola f_k(y) = (y − c_k)² coincides with its piecewise-linear interpolant
/// between consecutive integers, and because f_k is convex that interpolant is the maximum of
/// the secant lines s_kj(y) = f_k(j) + (2j + 1 − 2c_k)(y − j), j ∈ [lo_k, hi_k − 1] — but only
/// inside [lo_k, hi_k]; outside, the secants underestimate f_k. So with
///     min Σ_k weight_k · z_k   s.t.  z_k ≥ s_kj(y_k) ∀j,  y_k = Σ coeff·x,  lo_k ≤ y_k ≤ hi_k,
///     rows, bounds, x and y integer
/// every integer point has z_k = f_k(y_k) at the optimum and the MILP optimum equals the IQP
/// optimum, provided [lo_k, hi_k] contains y_k of some optimal point. The range comes from an
/// incumbent of value D (ISP's repaired start, optionally improved by its descent): any point
/// at least as good as D has
///     weight_k (y_k − c_k)² ≤ D − Σ_{l≠k} weight_l · min_{y ∈ ℤ ∩ box_l} (y − c_l)²,
/// which bounds y_k (and is intersected with the range implied by 0 ≤ x ≤ upper). These bounds
/// are variable bounds of the MILP, so the model is provably exact, not an approximation.
///
/// Lazy secants (outer approximation). If the bounded ranges hold more than
/// ExactOptions::fullSecantLimit secants in total, the model starts with the secants next to
/// c_k and next to the incumbent; after each Cbc solve, any form with z_k < f_k(y_k) gets the
/// two secants through (y_k, f_k(y_k)) and Cbc is re-run. Each round's model is a relaxation,
/// so its bound is a valid lower bound; a round without violated secants is optimal.
///
/// Status: kOptimal when Cbc proves optimality of a round with no violated secant; kFeasible
/// with lowerBound (the best Cbc bound of any round) at the time limit; kInfeasible when the
/// repair step proves that no integer point satisfies the rows (LP relaxation infeasible or the
/// repair MIP proven infeasible by Cbc). "Exact" means up to Cbc's LP tolerances (primal 1e-7;
/// optimality gap set to ~1e-10 absolute, 0 relative).
///
/// Why not Bonmin. Debian bookworm's coinor-libbonmin-dev 1.8.9 does install, compile and link
/// here (g++ 12, -std=c++20, `pkg-config bonmin`; a probe TMINLP solving
/// min (x0+x1−1.3)² + 0.001Σ(x−ℓ)² s.t. x0+x1 ≥ 1, x ∈ {0..4}² returned the right optimum
/// 0.09065), but: installing it pulled in 55 packages (Ipopt, MUMPS, ScaLAPACK, OpenMPI,
/// gfortran runtime, autotools); its NLP-based branch-and-bound solves every node with an
/// interior-point method, so node values are only accurate to Ipopt's tolerance (~1e-8) and
/// near-ties between integer points can be misranked; and it printed per-node NLP logs to
/// stdout with bb_log_level and print_level at 0. Because our objective is a sum of squares
/// of integer-valued forms, the MILP reformulation above is exact with Cbc alone (already a
/// dependency), simplex-accurate and silent. Bonmin is not used (and was uninstalled again).

#include <cstddef>
#include <memory>

#include "flexhex/solve/solver.hpp"

namespace flexhex::solve {

struct ExactOptions {
  /// Share of the time limit given to ISP's descent for the incumbent that bounds the form
  /// ranges. 0 (default): only ISP's repair step (or the warm start, if feasible). A better
  /// incumbent narrows the ranges but on the synthetic T-mesh programs of bench_solve.cpp Cbc
  /// was far faster than the descent (1 951 variables: 0.14 s cold vs 4.8 s with a full ISP
  /// run first, same optimum), so the default does not wait for it. Must be in [0, 1).
  double heuristicTimeFraction = 0;
  /// Add every secant up front if the bounded ranges hold at most this many in total.
  std::size_t fullSecantLimit = 20000;
};

std::unique_ptr<Solver> makeExactSolver(const ExactOptions& options);

}  // namespace flexhex::solve
