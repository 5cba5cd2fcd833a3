#pragma once
/// The object-space scale FlexHex supports. Geometry (volumes, solid angles, Jacobians,
/// untangling energies) multiplies up to six coordinates in double precision: coordinates of
/// 10¹⁵⁰ overflow to infinity and NaN there, those of a 10⁻¹⁵⁰ box underflow to zero, and the
/// stages would fail with misleading messages (a solid angle that is not a multiple of 90°).
/// The bounds leave a wide margin (10⁵⁰⁻⁶ = 10³⁰⁰ < DBL_MAX); boxes scaled by 10^±50 run through
/// `hexmesh` (tests/unit/test_scale_invariance.cpp). The reader checks files with this (with
/// line numbers), pipeline::prepare checks maps built in memory.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "flexhex/core/vec3.hpp"
#include "flexhex/mesh/tet_mesh.hpp"

namespace flexhex::mesh {

inline constexpr double kMaxCoordinate = 1e50;
inline constexpr double kMinExtent = 1e-50;

struct CoordinateScaleProblem {
  std::size_t vertex = 0;  ///< the offending vertex (the first one for a too small extent)
  std::string message;     ///< what is wrong and the fix
};

/// The first problem among n positions: a non-finite coordinate, one of magnitude above
/// kMaxCoordinate, or a bounding box (largest side) below kMinExtent but not 0.
[[nodiscard]] std::optional<CoordinateScaleProblem> findCoordinateScaleProblem(
    std::size_t n, const std::function<core::Vec3d(std::size_t)>& positionOf);

/// Throws core::Error(kInvalidInput) naming the vertex if the mesh's coordinates are outside
/// the supported scale.
void checkCoordinateScale(const TetMesh& mesh);

}  // namespace flexhex::mesh
