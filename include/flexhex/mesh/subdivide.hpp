#pragma once
/// Regular 1:8 subdivision of a seamless map: every tet is split into 8 at its exact edge
/// midpoints (4 corner tets and 4 tets around one diagonal of the inner octahedron). Used to
/// make larger inputs with known structure for scale benchmarks (issue #12) and tests.
///
/// The result is the same map on a finer mesh:
/// - object positions of new vertices are edge midpoints (in double: 0.5·(a + b));
/// - parameters are exact: the midpoint of the two corner parameters in each tet's own chart,
///   so a transition u' = R·u + t across a parent face holds unchanged across its 4 sub-faces
///   (the map stays exactly seamless iff the input is), and every child tet is an affine image
///   of its parent scaled by 1/2 in parameter and object space (positive volume in both, iff
///   the parent's is);
/// - wall facets and explicit feature faces are split into their 4 sub-triangles (walls keep
///   their spawn distance), feature edges into their 2 halves, feature vertices stay. The walls
///   cover the same surfaces, so they imply the same blocks and the same T-mesh (with longer
///   arc discretizations); singular and feature curves are the same curves, each singular edge
///   split in two.
///
/// Numbering (so that callers can relate the meshes): vertex v of the input keeps its id; the
/// midpoint of input edge e is vertex numVertices + e. The children of input tet t are tets
/// 8t … 8t+7 (corner tets 0..3 at the parent's corners 0..3, then the 4 octahedron tets).
/// The octahedron's diagonal is the shortest of its three in object space (ties: the first of
/// m01–m23, m02–m13, m03–m12), which keeps repeated subdivision from degrading tet shapes more
/// than necessary; the choice is per tet (the diagonal is interior, so neighbours need not agree).

#include "flexhex/mesh/seamless_map.hpp"

namespace flexhex::mesh {

struct SubdivideOptions {
  /// Number of 1:8 rounds (tets × 8^levels); ≥ 1.
  int levels = 1;
  /// Refuse results with more tets than this (32-bit ids: half-face ids are 4·tet + f).
  std::size_t maxTets = std::size_t{1} << 29;
};

/// The subdivided map (see above). `source` becomes "<input source> subdivided ×8^levels".
/// Throws core::Error(kInvalidArgument) for levels < 1 or a result above options.maxTets (before
/// allocating), core::Error(kInvalidInput) if the parameter array does not match the mesh.
SeamlessMap subdivide(const SeamlessMap& map, const SubdivideOptions& options = {});

}  // namespace flexhex::mesh
