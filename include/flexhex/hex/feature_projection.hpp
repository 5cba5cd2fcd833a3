#pragma once
/// Nearest-point projection onto the object-space features a hex vertex is bound to while the
/// mesh is untangled and smoothed: a feature curve (polyline of mesh edges) or a surface
/// (triangles of mesh faces). Exact features of the input stay where they are; hex vertices
/// only slide along them.

#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "flexhex/core/vec3.hpp"
#include "flexhex/mesh/seamless_map.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::hex {

using Segment = std::array<core::Vec3d, 2>;
using Triangle = std::array<core::Vec3d, 3>;

/// Closest point to p on a segment / a triangle (degenerate ones included).
core::Vec3d closestOnSegment(const Segment& s, const core::Vec3d& p);
core::Vec3d closestOnTriangle(const Triangle& t, const core::Vec3d& p);

/// Triangles bucketed in a uniform grid; project() searches rings of buckets around p until
/// no closer triangle can exist (a triangle in no searched bucket lies outside the searched
/// box, so it is at least as far as the box's nearest wall).
class SurfaceProjector {
 public:
  explicit SurfaceProjector(std::vector<Triangle> triangles = {});
  /// Nearest point; if `normal` is given, it receives the unit normal of the nearest triangle.
  /// `hint`, if given, is used as nearest()'s hint and receives the nearest triangle.
  [[nodiscard]] core::Vec3d project(const core::Vec3d& p, core::Vec3d* normal = nullptr,
                                    std::size_t* hint = nullptr) const;
  [[nodiscard]] bool empty() const { return triangles_.empty(); }
  /// The nearest triangle (index into the constructor's list; none if empty) and the nearest
  /// point on it. A `hint` (a triangle index, e.g. the answer for a nearby point) only speeds
  /// the search up: its distance bounds the search from the start, so that far buckets and
  /// triangles are skipped; on a tie the hint wins.
  [[nodiscard]] std::size_t nearest(const core::Vec3d& p, core::Vec3d& point,
                                    std::size_t hint = kNoHint) const;
  static constexpr std::size_t kNoHint = static_cast<std::size_t>(-1);
  [[nodiscard]] const Triangle& triangle(std::size_t k) const { return triangles_[k]; }

 private:
  [[nodiscard]] std::array<long, 3> cellOf(const core::Vec3d& p) const;
  [[nodiscard]] core::Vec3d cellLow(const std::array<long, 3>& cell) const;

  std::vector<Triangle> triangles_;
  std::vector<std::array<core::Vec3d, 2>> boxes_;  ///< per triangle: its bounding box
  core::Vec3d lo_, hi_;
  double cell_ = 1;
  std::array<long, 3> cells_{1, 1, 1};
  std::vector<std::uint32_t> offsets_, items_;
};

class PolylineProjector {
 public:
  explicit PolylineProjector(std::vector<Segment> segments = {});
  /// Nearest point; if `tangent` is given, it receives the unit direction of the nearest
  /// segment (the tangent space a vertex sliding on the curve moves in).
  [[nodiscard]] core::Vec3d project(const core::Vec3d& p, core::Vec3d* tangent = nullptr,
                                    std::size_t* hint = nullptr) const;
  [[nodiscard]] bool empty() const { return grid_.empty(); }

 private:
  /// The segments as degenerate triangles (a, b, b), bucketed like a surface's triangles.
  SurfaceProjector grid_;
};

/// Projectors for every feature curve and feature surface of a T-mesh (from its arcs and
/// patches), and one for the whole boundary (surface vertices without a feature surface).
class FeatureProjectors {
 public:
  FeatureProjectors(const mesh::SeamlessMap& map, const tmesh::TMesh& tm);
  /// Nearest point on the curve / surface; p itself if the id has no projector. The optional
  /// outputs receive the curve's unit tangent / the surface's unit normal there (zero if there
  /// is no projector), for optimisers that move vertices in the tangent space. `hint`: as in
  /// SurfaceProjector::project, for callers that project the same vertex again and again.
  [[nodiscard]] core::Vec3d onCurve(core::FeatureCurveId c, const core::Vec3d& p,
                                    core::Vec3d* tangent = nullptr,
                                    std::size_t* hint = nullptr) const;
  [[nodiscard]] core::Vec3d onSurface(core::FeatureSurfaceId s, const core::Vec3d& p,
                                      core::Vec3d* normal = nullptr,
                                      std::size_t* hint = nullptr) const;

 private:
  std::map<std::uint32_t, PolylineProjector> curves_;
  std::map<std::uint32_t, SurfaceProjector> surfaces_;
  SurfaceProjector boundary_;
};

}  // namespace flexhex::hex
