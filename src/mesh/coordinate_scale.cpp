#include "flexhex/mesh/coordinate_scale.hpp"

#include <algorithm>
#include <cmath>

#include "flexhex/core/error.hpp"
#include "flexhex/core/format.hpp"

namespace flexhex::mesh {

std::optional<CoordinateScaleProblem> findCoordinateScaleProblem(
    std::size_t n, const std::function<core::Vec3d(std::size_t)>& positionOf) {
  if (n == 0) return std::nullopt;
  const auto g = [](double v) { return core::formatNumber(v); };
  core::Vec3d lo = positionOf(0), hi = lo;
  std::size_t largest = 0;
  double largestValue = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const core::Vec3d p = positionOf(i);
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(p[k]))
        return CoordinateScaleProblem{
            i, "vertex " + std::to_string(i) + " has a non-finite coordinate (" + g(p[k]) + ")"};
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
      if (std::abs(p[k]) > largestValue) {
        largestValue = std::abs(p[k]);
        largest = i;
      }
    }
  }
  if (largestValue > kMaxCoordinate)
    return CoordinateScaleProblem{
        largest, "vertex " + std::to_string(largest) + " has a coordinate of magnitude " +
                     g(largestValue) + ", more than the supported " + g(kMaxCoordinate) +
                     " (object-space computations in double precision would overflow); "
                     "scale the mesh down"};
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (extent > 0 && extent < kMinExtent)
    return CoordinateScaleProblem{
        0, "the mesh's bounding box is only " + g(extent) + " across, less than the supported " +
               g(kMinExtent) +
               " (object-space computations in double precision would underflow); "
               "scale the mesh up"};
  return std::nullopt;
}

void checkCoordinateScale(const TetMesh& mesh) {
  const auto problem = findCoordinateScaleProblem(
      mesh.numVertices(), [&](std::size_t i) { return mesh.position(VertexId::fromIndex(i)); });
  if (problem) throw core::Error(core::ErrorCode::kInvalidInput, problem->message);
}

}  // namespace flexhex::mesh
