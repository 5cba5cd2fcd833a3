#pragma once
/// Integer-sheet pump (ISP, [BBC24] with the modifications of paper App. A): a greedy integer
/// descent whose steps ("integer sheets") are found by small LPs that keep every row.
///
/// Algorithm (all LPs share one Clp model over Δ⁺, Δ⁻ ≥ 0, x' = x + Δ⁺ − Δ⁻):
///  1. Repair: if the start point violates rows, minimise a weighted L1 step subject to all
///     rows on x' and 0 ≤ x' ≤ upper. An infeasible LP proves the program infeasible. A
///     fractional vertex is rounded; if rounding breaks a row the step is re-solved as a MIP
///     (Cbc).
///  2. Sweeps: variables ordered by |x_i − ℓ_i| descending (ℓ = varTarget, or the
///     single-variable optimum x_i* when varTarget is empty); for each, an LP forcing
///     Δ_i^± ≥ 1 towards ℓ_i (and, separately, towards x_i*), minimising Σ u·Δ with
///     three-tier unfavourability u; the step is taken iff the objective strictly decreases.
///     If a candidate's LP gives no descent, it is retried with tiers from
///     max(±(ℓ−x), ±(x*−x)). Sweeps repeat while they improve (skipping candidates that
///     failed and whose neighbourhood has not changed since, see skipUntouched); the last
///     sweep before step 3 always tries every candidate.
///  3. Pairs: when a sweep takes no step, forced ±1 moves on pairs of variables that share a
///     SquaredForm (the direction that keeps that form's value), filtered to pairs whose
///     isolated move decreases the objective. Any success returns to step 2.
/// Stops when nothing improves or at the time limit. Always kFeasible (a heuristic; lower bound
/// −∞) unless infeasible/failed. Each accepted step strictly decreases the objective by more
/// than a relative 1e-12, so it terminates.

#include <cstddef>
#include <limits>
#include <memory>

#include "flexhex/solve/solver.hpp"

namespace flexhex::solve {

enum class IspStart {
  kZeros,          ///< x = 0 (the paper's Algorithm 1 start)
  kRoundedTarget,  ///< x = round(varTarget) clamped to bounds (zeros if varTarget is empty)
};

struct IspOptions {
  /// Start point when SolveOptions::warmStart is empty.
  IspStart start = IspStart::kZeros;
  /// Unfavourability of a unit of Δ on a variable whose isolated ±1 would decrease the
  /// objective (low), change it by at most half its curvature (medium), or increase it (high).
  /// Strongly separated tiers work best: on synthetic T-mesh programs (bench_solve.cpp; 12
  /// seeds each of 30 patches/scale 4, 100/8, 100/30) the mean gap to the optimum was
  /// 5.9/2.8/1.8% with (1, 4, 16), 4.7/1.7/1.6% with (1, 10, 100), no better with wider
  /// spreads and 8.8/5.6/4.5% with (1, 2, 4).
  double weightLow = 1;
  double weightMedium = 10;
  double weightHigh = 100;
  /// Retry a failed candidate with the max(±(ℓ−x), ±(x*−x)) tiers (App. A).
  bool alternativeWeights = true;
  /// Two-variable moves for pairs coupled by a form when single steps are exhausted.
  bool pairMoves = true;
  /// Re-solve a fractional, non-roundable step as a MIP with Cbc (otherwise the candidate is
  /// skipped; the repair step always falls back).
  bool mipFallback = true;
  /// Between full sweeps, skip a candidate whose LP failed until an accepted step touches a
  /// variable sharing a row or form with it (every descent still ends with a full sweep).
  bool skipUntouched = true;
  /// Cap on the descent (steps 2–3) in seconds, on top of SolveOptions::timeLimitSeconds,
  /// which bounds the whole solve including the repair. 0: repair only.
  double maxDescentSeconds = std::numeric_limits<double>::infinity();
  /// Time cap of one fallback MIP in the descent (the repair MIP gets the whole budget).
  double mipTimeLimitSeconds = 10;
};

std::unique_ptr<Solver> makeIspSolver(const IspOptions& options);

}  // namespace flexhex::solve
