#pragma once
/// Element quality of a hex mesh: the scaled Jacobian, the measure hex-meshing papers report and
/// ParaView (vtkMeshQuality) and HexaLab colour by.
///
/// Definition, chosen to match Verdict's v_hex_scaled_jacobian so our figures are comparable with
/// what users see there (Verdict User Manual, Stimpson et al. 2007, "Hexahedron: Scaled
/// Jacobian", VTK Utilities/verdict/docs/VerdictUserManual2007/HexScaledJacobian.tex: "the
/// minimum determinant of the Jacobian matrix evaluated at each corner and the center of the
/// element, divided by the corresponding edge lengths", q = min over i = 0…8):
///  - at each corner, the three hex edges leaving it, each signed to point along the hex's local
///    +x, +y, +z (i.e. the trilinear map's partial derivatives there);
///  - at the centre, the principal axes X_a = (sum of the 4 corners with local coordinate a = 1)
///    − (sum of the 4 with a = 0), i.e. 4 × the partial derivatives at the centre.
/// Each of the 9 values is det[c1 c2 c3] / (|c1||c2||c3|) ∈ [−1, 1]. The centre matters: a hex
/// whose top face is turned by 180° has good-looking corners but a singular map at the centre.
///
/// One deliberate difference: Verdict returns VERDICT_DBL_MAX (1e30) when a vector is (nearly)
/// zero; we return 0, so a degenerate hex counts as non-positive and min/mean stay meaningful.

#include <array>
#include <cstddef>
#include <vector>

#include "flexhex/core/vec3.hpp"
#include "flexhex/mesh/hex_mesh.hpp"

namespace flexhex::hex {

/// The trilinear map's Jacobians at the 9 points where the scaled Jacobian is measured, as
/// column triples: [0..7] at the corners (the corner's three edges, each signed to point along
/// local +x, +y, +z) and [8] at the centre (Verdict's principal axes: 4 × the derivatives
/// there). Untangling (hex_energy.hpp) works on the same nine.
using HexJacobians = std::array<std::array<core::Vec3d, 3>, 9>;
[[nodiscard]] HexJacobians hexJacobians(const std::array<core::Vec3d, 8>& corners);

/// Scaled Jacobian of one hex given its corners in VTK order (mesh/hex_mesh.hpp): the minimum
/// over its 8 corners and its centre (see above). 1 for a positively oriented box, ≤ 0 for an
/// inverted or degenerate hex. A vector shorter than 1e-12 × the longest hex edge counts as
/// zero and gives 0 for that point (degenerate), never NaN.
[[nodiscard]] double scaledJacobian(const std::array<core::Vec3d, 8>& corners);

/// The minimum over the 8 corners of the unscaled corner Jacobian determinant det[c1 c2 c3] (six
/// times the volume of the corner tet; the centre is not included). Unlike the scaled value it
/// keeps the element size (length³) and needs no normalisation, as untangling objectives want.
[[nodiscard]] double minCornerJacobian(const std::array<core::Vec3d, 8>& corners);

struct HexQuality {
  std::vector<double> scaledJacobian;  ///< per hex
  /// Over all hexes; both 0 for an empty mesh.
  double minScaledJacobian = 0, meanScaledJacobian = 0;
  std::size_t nonPositive = 0;  ///< hexes with scaled Jacobian ≤ 0

  /// Number of hexes whose scaled Jacobian is strictly below `threshold`.
  [[nodiscard]] std::size_t below(double threshold) const;
};

/// Scaled Jacobian of every hex and the summary. Throws core::Error(kInvalidArgument) if a hex
/// refers to a vertex index ≥ mesh.numVertices().
/// The 8 corner positions of hex h in VTK order. Throws core::Error(kInvalidArgument) if the hex
/// refers to a vertex the mesh does not have.
[[nodiscard]] std::array<core::Vec3d, 8> hexCorners(const mesh::HexMesh& mesh, std::size_t h);

[[nodiscard]] HexQuality measureQuality(const mesh::HexMesh& mesh);
/// The summary of per-hex scaled Jacobians already computed (as measureQuality computes it).
[[nodiscard]] HexQuality summarizeQuality(std::vector<double> scaledJacobians);

}  // namespace flexhex::hex
