#pragma once
/// Object-space solid angles at T-mesh elements: how much of a small sphere around a point
/// of the element lies inside the domain (4π inside, 2π on a flat boundary, 2α on a feature
/// edge of dihedral angle α, less at convex corners). Hex corners that meet at a point must
/// share this solid angle, and a non-degenerate (convex) hex corner covers less than 2π, so a
/// hex vertex needs more than Ω / 2π hex corners (vertex rule, docs/design.md).

#include <vector>

#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::quant {

struct ObjectAngles {
  std::vector<double> node;   ///< per node: solid angle at its vertex
  std::vector<double> arc;    ///< per arc: 2 × the dihedral angle around it (its interior points)
  std::vector<double> patch;  ///< per patch: 2π on the boundary, 4π inside
};

ObjectAngles computeObjectAngles(const mesh::SeamlessMap& map, const tmesh::TMesh& tm);

/// The fewest hex corners a vertex of solid angle Ω can have without a degenerate corner.
int minimumHexCorners(double solidAngle);

}  // namespace flexhex::quant
