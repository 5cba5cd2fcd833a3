#pragma once
/// Whole-mesh minimisation of the untangling energy (untangle.hpp, hex_energy.hpp) by L-BFGS
/// (lbfgs.hpp) over all movable vertices at once. Feature-curve vertices move along the
/// curve's tangent and surface vertices in the surface's tangent plane, and every step is
/// projected back onto the curve / surface (a retraction); feature nodes stay fixed.
///
/// Phases:
///  1. Untangling (only if a hex is inverted): Garanzha et al.'s ε continuation — minimise at ε,
///     then σ = max(1 − E/E_prev, 0.1), μ = (1 − σ) χ(D⁻, ε) and ε ← √(μ(μ − D⁻)) (so that
///     χ(D⁻, ε) = μ; their 2√… is for χ written with ε² instead of our 4ε²) if the smallest
///     normalised determinant D⁻ < μ, else a tiny ε — until D⁻ > 0.
///  1b. Local escape (only if phase 1 ends with a hex inverted): the inverted hexes and a few
///     rings around them are re-initialised by Laplacian smoothing (region_smoothing.hpp) and
///     phase 1 runs again on that region alone; a round is kept only if fewer hexes are left
///     inverted (ImproveOptions::escapeRounds …; report escapeRounds, escapesKept).
///  2. Quality: minimise at a tiny ε (a barrier); the line search rejects any step that makes a
///     non-inverted hex inverted (at any of its 9 Jacobian points), so phase 2 never inverts.
///  3. Max-min: the energy optimum is not the best worst hex; the hexes below a quality
///     threshold get larger weights and phase 2 runs again, a few rounds, keeping the state
///     with the best (fewest inverted, largest minimum, largest mean) scaled Jacobian.
/// Hexes whose 8 corners are all fixed are left out: nothing can move them.

#include <cstdint>
#include <vector>

#include "flexhex/hex/feature_projection.hpp"
#include "flexhex/hex/placement.hpp"
#include "flexhex/hex/untangle.hpp"

namespace flexhex::hex {

/// Runs the phases on `placed` (positions updated in place, never to a state worse than the
/// start by the order above) and fills report.iterations, epsilonUpdates, hitCap and notes.
/// `quality` holds every hex's scaled Jacobian at the start and receives them at the end
/// (kept up to date per phase for the hexes that can move, not recomputed for the whole mesh).
void globalUntangle(PlacedHexMesh& placed, const FeatureProjectors& features,
                    const std::vector<double>& referenceSizes, const ImproveOptions& options,
                    ImproveReport& report, std::vector<double>& quality);

/// For hexes that pass at the energy's points but that the Jacobian certificate refuses: the
/// phase-1 continuation, then a guarded barrier run, on them and regionRings rings around, with
/// their energy, D⁻ and guard at the 5×5×5 lattice (EnergyPoints::kDenseLattice) and every
/// other hex's at the usual points. Positions updated in place (the caller certifies and
/// decides whether to keep them).
void pushHexes(PlacedHexMesh& placed, const FeatureProjectors& features,
               const std::vector<double>& referenceSizes, const ImproveOptions& options,
               const std::vector<std::uint32_t>& hexes, ImproveReport& report);

}  // namespace flexhex::hex
