#pragma once
/// A critical curve's T-mesh arcs walked end to end as one polyline of object positions, for
/// the geometry rules that measure a curve's chords (apriori_constraints) and tangents
/// (feature_corner_rule).

#include <optional>
#include <vector>

#include "flexhex/core/vec3.hpp"
#include "flexhex/mesh/tet_mesh.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::quant {

struct CurvePolylinePoints {
  /// From an end node (or, closed, any node) along every arc; closed: the first point again
  /// at the end.
  std::vector<core::Vec3d> points;
  bool closed = false;  ///< no node ends just one of the arcs
};

/// The chain of `arcs` (non-empty); nullopt if they branch or fall apart.
std::optional<CurvePolylinePoints> walkCurvePolyline(const mesh::TetMesh& mesh,
                                                     const tmesh::TMesh& tm,
                                                     const std::vector<tmesh::ArcId>& arcs);

}  // namespace flexhex::quant
