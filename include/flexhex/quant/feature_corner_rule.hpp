#pragma once
/// Straight-feature rule (ours, geometry-aware flexibility, docs/design.md "Structure checks"):
/// two hex edges of one quad that meet at a hex vertex must not both run along the same
/// feature curve where that curve is straight — the quad's corner there would be 180°, and
/// no placement can fix it since feature-curve vertices stay on their curve. A singularity
/// that the quantization merges into a straight feature edge makes exactly this (the feature
/// "turns" in the layout where the object's edge does not).

#include <vector>

#include "flexhex/mesh/seamless_map.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"
#include "flexhex/quant/structure_check.hpp"

namespace flexhex::quant {

/// Largest object-space angle between the two feature-curve chords of such a quad corner
/// (v → w₁, v → w₂, the chords' ends estimated on the curve's polyline) that is accepted.
inline constexpr double kMaxFeatureCornerAngle = 2.9670597283903604;  // 170°

/// Every merged hex vertex with a quad corner whose two edges both lie on one feature curve
/// with a chord angle above kMaxFeatureCornerAngle. A violation separates the edge midpoint
/// that was merged onto the curve from it (the link path from the grid point the quad's block
/// has there to the nearest point of the curve), or, if both edges are the block's own curve
/// arcs, the vertex from the curve.
///
/// refinable (QuantizeOptions::refinableLayout): the angle is taken between the curve's
/// tangents at v instead of the chords — the two directions from v to the points a tenth of
/// the way along the curve towards w₁ and w₂ (kTangentFraction) — as a refinement of the
/// layout sees it: its quad at v has short edges along the curve, so a corner on a smooth
/// stretch of a curved curve (a 90° chord angle on a circle) becomes ~180° there.
std::vector<StructureViolation> findStraightFeatureCorners(const mesh::SeamlessMap& map,
                                                           const tmesh::TMesh& tm,
                                                           const IntegerGridGraph& graph,
                                                           bool refinable = false);

/// The share of the stretch v → wᵢ along the curve over which the refinable variant measures
/// the tangent (a refinement into about 10 fine edges per layout edge, and long enough to
/// average the tessellation's own small kinks).
inline constexpr double kTangentFraction = 0.1;

}  // namespace flexhex::quant
