#pragma once
/// Re-initialisation of a small region of a hex mesh for the untangler's local escape
/// (global_untangle.hpp): where the ε continuation ends with hexes still inverted, the
/// untangling energy sits in a local minimum whose fold the L-BFGS steps cannot undo (the
/// region's vertices would have to pass through a worse state first). Uniform Laplacian
/// smoothing of the region's movable vertices, its surroundings held fixed, forgets the fold: on
/// a region that is a topological ball its discrete harmonic positions are usually untangled
/// or nearly so (no guarantee in 3-D), and the ε continuation then starts from there.

#include <cstdint>
#include <vector>

#include "flexhex/hex/feature_projection.hpp"
#include "flexhex/hex/placement.hpp"

namespace flexhex::hex {

/// `iterations` Jacobi sweeps x_v ← mean of v's hex-edge neighbours over the vertices with
/// region[v] set that are not feature nodes; curve and surface vertices are projected back onto
/// their feature after every sweep. Vertices outside the region do not move. Returns how many
/// vertices moved.
std::size_t smoothRegion(PlacedHexMesh& placed, const FeatureProjectors& features,
                         const std::vector<std::uint8_t>& region, int iterations);

}  // namespace flexhex::hex
