#pragma once
/// Certified validity of trilinear hexes: is the Jacobian determinant of the trilinear map
/// positive on the whole unit cube, not only at the 8 corners and the centre where the scaled
/// Jacobian (quality.hpp) looks?
///
/// det J of a trilinear map is a polynomial of degree (2, 2, 2) in the local coordinates
/// (u, v, w). Written in the tensor-product Bernstein basis of degree 2 per variable it has 27
/// coefficients b_abc (a, b, c ∈ {0, 1, 2}); the basis functions are non-negative and sum to 1,
/// so min_abc b_abc ≤ det J ≤ max_abc b_abc on the whole cube (the derivation is in
/// jacobian_certificate.cpp and docs/design.md). Hence:
///  - all 27 coefficients > 0 ⇒ det J > 0 everywhere: certified;
///  - the 8 corner coefficients are det J at the corners, so one of them ≤ 0 ⇒ not valid;
///  - otherwise the cube is split in halves along each axis (de Casteljau at 1/2, exact up to
///    rounding) and each octant is tested the same way, whose corner coefficients are values of
///    det J inside the hex; this converges (the coefficients of a sub-box approach the values of
///    det J there quadratically in its size), so up to a depth limit it either certifies or
///    finds a point with det J ≤ 0; undecided hexes are reported as uncertified.
///
/// Rounding: coefficients are computed in double precision, with a conservative forward error
/// bound E (a few ulps of the product of the hex's edge lengths, see the .cpp). "Positive" means
/// greater than E and a corner value ≤ E counts as non-positive: a hex whose Jacobian is within
/// rounding of 0 is degenerate, not valid. The verdicts are therefore sound for the double
/// coordinates as given: kPositive is a proof, kNonPositive exhibits a point with det J ≤ E.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "flexhex/core/vec3.hpp"
#include "flexhex/mesh/hex_mesh.hpp"

namespace flexhex::hex {

/// The 27 Bernstein coefficients of det J, index a + 3 b + 9 c for the degrees a, b, c in the
/// local x, y, z of VTK's corner order (mesh/hex_mesh.hpp).
using JacobianBernstein = std::array<double, 27>;

/// The Bernstein coefficients of the Jacobian determinant of the trilinear hex with these
/// corners (VTK order). Coefficient (2a', 2b', 2c') for a', b', c' ∈ {0, 1} is det J at the
/// corner with local offsets (a', b', c'), i.e. the unscaled corner Jacobian.
[[nodiscard]] JacobianBernstein jacobianBernstein(const std::array<core::Vec3d, 8>& corners);

enum class JacobianVerdict : std::uint8_t {
  kPositive,     ///< det J > 0 on the whole hex (certified)
  kNonPositive,  ///< det J ≤ 0 (up to rounding) at some point of the hex, found
  kUndecided,    ///< neither shown within the subdivision limits (uncertified)
};

struct JacobianCertificateOptions {
  /// Subdivision levels at most (each level halves the box along all three axes).
  int maxDepth = 6;
  /// Boxes examined per hex at most (the root counts); bounds the work on a nearly degenerate
  /// hex, which would otherwise need the whole octree down to maxDepth.
  int maxBoxes = 512;
};

struct HexJacobianCertificate {
  JacobianVerdict verdict = JacobianVerdict::kUndecided;
  int boxes = 0;     ///< boxes examined (1: decided from the 27 coefficients alone)
  int maxDepth = 0;  ///< deepest subdivision level reached
};

/// Decides whether the hex's Jacobian determinant is positive on the whole hex (see above).
[[nodiscard]] HexJacobianCertificate certifyHexJacobian(
    const std::array<core::Vec3d, 8>& corners, const JacobianCertificateOptions& options = {});

/// The certificate of every hex of a mesh.
struct MeshJacobianCertificate {
  std::vector<JacobianVerdict> verdict;  ///< per hex
  std::size_t certified = 0;             ///< kPositive
  std::size_t uncertified = 0;           ///< kUndecided
  std::size_t negative = 0;              ///< kNonPositive
  std::size_t subdivided = 0;            ///< hexes that needed more than the root box
  int maxDepth = 0;                      ///< deepest subdivision level over all hexes
  double seconds = 0;

  /// Every hex certified positive (true for an empty mesh).
  [[nodiscard]] bool allCertified() const { return certified == verdict.size(); }
};

/// certifyHexJacobian for every hex. Throws core::Error(kInvalidArgument) if a hex refers to a
/// vertex index ≥ mesh.numVertices().
[[nodiscard]] MeshJacobianCertificate certifyMeshJacobians(
    const mesh::HexMesh& mesh, const JacobianCertificateOptions& options = {});

}  // namespace flexhex::hex
