#pragma once
/// Dihedral rule (ours, geometry-aware flexibility, docs/design.md "Structure checks"): the
/// hexes around a hex edge share the object's dihedral angle there, and a non-degenerate hex
/// has dihedral angles below π, so a hex edge needs more hexes around it than α / π — three
/// inside the volume, two on a flat face, one on a convex crease or a curved surface (where hex
/// edges are chords). The paper's index bounds count singular curves, not the geometry; they
/// admit a singularity merged into a flat face, where a single hex then spans the face's
/// 180° (e.g. the one-hex triangular prism).

#include <vector>

#include "flexhex/quant/bundle_search.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"
#include "flexhex/quant/object_angles.hpp"
#include "flexhex/quant/structure_check.hpp"

namespace flexhex::quant {

/// Hexes around the hex edge whose midpoint's merged grid points `search` has settled: per
/// distinct block position, the quadrants of the block's grid around the edge (0 for blocks
/// without volume).
int hexesAroundEdge(const tmesh::TMesh& tm, const IntegerGridGraph& graph,
                    const BundleSearch& search);

/// Every merged hex-edge midpoint (resolution-2 points with one odd block coordinate that some
/// link touches) whose hex count is below minimumHexesAroundEdge(α), α the smallest edge
/// demand (ObjectAngles::arcEdge/patchEdge) among its merged points. A violation constrains
/// the link paths from the most demanding point to the points of larger demand merged into it
/// (or to every other point if all are equal).
std::vector<StructureViolation> findDihedralViolations(const tmesh::TMesh& tm,
                                                       const IntegerGridGraph& graph,
                                                       const ObjectAngles& angles);

}  // namespace flexhex::quant
