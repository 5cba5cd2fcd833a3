#pragma once
/// Surface fidelity of a hex mesh: the two-sided distance between its boundary quad surface and
/// the input's boundary triangle surface (issue #11 item 6).
///
/// Both directions are estimated by sampling: every element of one surface contributes points
/// (corners, edge midpoints, the centre and a regular interior grid; denser on elements that
/// are long compared with the other surface's elements), and each sample's exact distance to
/// the other surface is found with a uniform bucket grid (hex/feature_projection.hpp). The
/// maxima are lower bounds of the true one-sided Hausdorff distances (tight up to the sample
/// spacing, which is reported); the means are area-weighted.
///
/// An output quad is bilinear and in general not planar; as the target of input → output
/// queries it is represented by the four triangles joining its edges to its bilinear centre,
/// which agrees with the bilinear patch on its corners, edges and centre. The out → in samples
/// are taken on the bilinear patch itself.

#include <array>
#include <cstdint>
#include <vector>

#include "flexhex/core/vec3.hpp"
#include "flexhex/hex/feature_projection.hpp"
#include "flexhex/mesh/hex_mesh.hpp"
#include "flexhex/mesh/tet_mesh.hpp"

namespace flexhex::hex {

using Quad = std::array<mesh::HexMesh::VertexIndex, 4>;

/// The boundary quads of a hex mesh (hex faces that belong to exactly one hex), oriented
/// outward, in the order of the hexes. Faces are matched by their vertex sets.
std::vector<Quad> boundaryQuads(const mesh::HexMesh& mesh);

/// The boundary faces of a tet mesh as triangles.
std::vector<Triangle> boundaryTriangles(const mesh::TetMesh& mesh);

struct SurfaceDistanceOptions {
  /// Target sample spacing as a fraction of the smaller of the two surfaces' mean edge
  /// lengths; an element gets about (its longest edge / spacing) samples per side.
  double spacingFraction = 0.5;
  /// Samples per element side at least / at most (the lower bound gives corners, edge
  /// midpoints and interior points on every element; the upper bound caps the cost of an
  /// element much larger than the other surface's).
  int minPerSide = 4;
  int maxPerSide = 16;
};

/// One direction of the distance, in object units.
struct OneSidedDistance {
  double max = 0;   ///< largest sample distance (Hausdorff estimate of this direction)
  double mean = 0;  ///< area-weighted mean sample distance
  std::size_t samples = 0;
  core::Vec3d worst;        ///< the sample where the maximum is attained
  core::Vec3d worstTarget;  ///< its nearest point on the other surface
};

struct SurfaceDistance {
  OneSidedDistance inToOut;  ///< from the input surface to the hex mesh's boundary
  OneSidedDistance outToIn;  ///< from the hex mesh's boundary to the input surface
  double diagonal = 0;       ///< the input surface's bounding-box diagonal
  std::size_t inputTriangles = 0, outputQuads = 0;
  /// The boundary quad outToIn.worst lies on (its vertices; all 0 if there are no samples).
  Quad worstOutputQuad{};
  double seconds = 0;

  /// max(inToOut.max, outToIn.max): the two-sided Hausdorff estimate.
  [[nodiscard]] double hausdorff() const;
  /// The mean of the two directions' means.
  [[nodiscard]] double mean() const;
  /// d relative to the bounding-box diagonal (0 if the diagonal is 0).
  [[nodiscard]] double relative(double d) const;
};

/// The two-sided distance between `mesh`'s boundary quads and `input`'s triangles. Empty
/// surfaces give zero distances (and zero sample counts).
SurfaceDistance measureSurfaceDistance(const mesh::HexMesh& mesh,
                                       const std::vector<Triangle>& input,
                                       const SurfaceDistanceOptions& options = {});
/// The same with the mesh's boundaryQuads already known (they cost a sort of all hex faces).
SurfaceDistance measureSurfaceDistance(const mesh::HexMesh& mesh, const std::vector<Quad>& quads,
                                       const std::vector<Triangle>& input,
                                       const SurfaceDistanceOptions& options = {});

}  // namespace flexhex::hex
