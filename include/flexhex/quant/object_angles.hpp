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
  core::IdVector<core::NodeId, double> node;  ///< solid angle at the node's vertex
  core::IdVector<core::ArcId, double> arc;    ///< 2 × the dihedral angle around the arc's interior
  core::IdVector<core::PatchId, double> patch;  ///< 2π on the boundary, 4π inside
  /// The dihedral angle a hex edge through an interior point of the element must share among
  /// its hexes (dihedral rule, dihedral_rule.hpp): 2π inside; on the boundary π where the
  /// surface is flat (patch: all its faces coplanar; arc: a non-crease arc between flat
  /// patches), the crease's dihedral on a feature-like arc (|α − π| ≥ kCreaseAngle), and 0 on
  /// curved boundary — hex edges there are chords, and their hexes' dihedrals can stay below π.
  core::IdVector<core::ArcId, double> arcEdge;
  core::IdVector<core::PatchId, double> patchEdge;
};

/// Dihedral angles within this of π count as a smooth (non-crease) boundary arc (radians).
inline constexpr double kCreaseAngle = 0.1745329251994330;  // 10°
/// Face normals within this angle of each other make a patch flat (radians).
inline constexpr double kFlatPatchAngle = 0.0087266462599716;  // 0.5°

/// refinable (QuantizeOptions::refinableLayout): judge smooth boundary as a *refined* mesh of
/// the layout sees it, not as the layout's own hexes do. A layout hex edge or corner on a
/// smooth surface is subdivided, and the fine hexes there meet the surface at its tangent
/// plane, not at the layout's chord: so a curved patch and a non-crease arc demand π like flat
/// ones (no chord exemption), and a boundary node or non-crease arc whose solid angle is within
/// 2·kCreaseAngle of 2π counts as exactly 2π (two hex corners at least, like a flat face).
ObjectAngles computeObjectAngles(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                                 bool refinable = false);

/// The fewest hex corners a vertex of solid angle Ω can have without a degenerate corner.
int minimumHexCorners(double solidAngle);

/// The fewest hexes around a hex edge of dihedral demand α (ObjectAngles::arcEdge/patchEdge):
/// every hex's dihedral stays below π − kCreaseAngle, so 1 for α < π − 10°, 2 for a flat face,
/// 3 inside.
int minimumHexesAroundEdge(double dihedral);

}  // namespace flexhex::quant
