#pragma once
/// The untangling energy of one hex (see untangle.hpp) and its exact gradient: a sum over the
/// nine points where the scaled Jacobian is measured — the 8 corners (edge matrices) and the
/// centre (principal axes / 4) — of
///     f(J) = |J|²_F / (6 χ^{2/3}) + (det² J + 1) / (4 χ),   χ = (det J + √(det² J + 4ε²)) / 2,
/// with J divided by the hex's reference size. EnergyPoints::kLattice adds the other 18 points
/// of the lattice {0, ½, 1}³ (edge midpoints and face centres; J = the trilinear map's
/// derivatives there): a hex can be inverted inside with its 9 points positive, and the
/// Jacobian certificate (jacobian_certificate.hpp) refuses it; the barrier at 27 points keeps
/// det J positive on a much finer sample of the hex. EnergyPoints::kDenseLattice samples the
/// 5×5×5 lattice {0, ¼, ½, ¾, 1}³ (125 points, ~12× the 9-point cost): only for the few hexes
/// that pass at 27 points but that the certificate still refuses (their det J < 0 lies at
/// quarter points, e.g. (0, 1, ¼) on 2017_femur-shell1's block-structured mesh).

#include <array>
#include <vector>

#include "flexhex/core/vec3.hpp"
#include "flexhex/hex/placement.hpp"
#include "flexhex/mesh/seamless_map.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::hex {

enum class EnergyPoints { kCornersAndCentre, kLattice, kDenseLattice };

/// Energy of a hex with the given corners (VTK order), reference size and ε; if `gradient` is
/// given, it receives ∂E/∂corner for each of the 8 corners; if `minDet` is given, the smallest
/// of the nine normalised determinants (as hexMinNormalizedDet, without a second pass; of all
/// 27 with kLattice).
double hexEnergy(const std::array<core::Vec3d, 8>& corners, double size, double eps,
                 std::array<core::Vec3d, 8>* gradient = nullptr, double* minDet = nullptr,
                 EnergyPoints points = EnergyPoints::kCornersAndCentre);

/// x^(−1/3), within 2 ulps of 1 / std::cbrt(x) for normal x: a seed from the bits (the biased
/// exponent times −1/3, 3.5% off at worst), then twice y ← y (1 − r)^(−1/3) with r = 1 − x y³
/// and the binomial series cut after r⁴ (error ≈ 0.12 r⁵: 1.6e-6 after the first step, rounding
/// after the second). No libm call: glibc's cbrt with its frexp/ldexp was a quarter of the
/// untangler's time. Zero, subnormals, ∞ and NaN go to std::cbrt.
[[nodiscard]] double inverseCbrt(double x);

/// Reference size of every hex: s_h = ∛(object volume of the hex's block / hexes of the block),
/// so that the volume term asks each block's hexes to share its volume equally.
[[nodiscard]] std::vector<double> hexReferenceSizes(const PlacedHexMesh& placed,
                                                    const mesh::SeamlessMap& map,
                                                    const tmesh::TMesh& tm);

/// The smallest determinant among the nine (kLattice: 27, kDenseLattice: 125) normalised
/// Jacobians.
double hexMinNormalizedDet(const std::array<core::Vec3d, 8>& corners, double size,
                           EnergyPoints points = EnergyPoints::kCornersAndCentre);

}  // namespace flexhex::hex
