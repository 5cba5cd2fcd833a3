#pragma once
/// Initial hex-mesh geometry (DESIGN §3.5 steps 2 and 3): every hex vertex is classified by
/// the most constraining T-mesh element among the grid points merged into it, and placed by
/// mapping its integer position into the parameter box of that element and back to object
/// space through the seamless map (point location in the element's tets or faces).
///
/// - Node: the node's own mesh vertex (exact).
/// - Arc point t of q: at parametric arc length t/q · ℓ along the arc's edge chain (so it lies
///   on the arc's polyline: feature curves are hit exactly).
/// - Patch point (s, t) of W × H: the patch rectangle's point (s/W, t/H) located among the
///   patch's faces (so it lies on the patch: feature and boundary surfaces are hit exactly).
/// - Block interior point: the block box's point (i/Q₀, j/Q₁, k/Q₂) located among its tets.
///
/// Where zero arcs merge several grid points into one vertex, the most constrained kind wins
/// (feature node, feature-curve point, feature or boundary surface point, then other nodes,
/// arcs, patches, block interiors) and equally constrained candidates are averaged.
///
/// This placement is *not* a valid mesh in general: element maps disagree across T-junctions
/// and collapsed elements squash their neighbours. Untangling and smoothing come after it;
/// the caller measures quality (hex/quality.hpp) and must not pass inverted hexes off as a
/// result.

#include <cstdint>
#include <vector>

#include "flexhex/hex/grid_refinement.hpp"
#include "flexhex/hex/hex_connectivity.hpp"
#include "flexhex/mesh/hex_mesh.hpp"
#include "flexhex/mesh/seamless_map.hpp"
#include "flexhex/quant/quantization.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::hex {

/// How a hex vertex may move when the mesh is improved, from most to least constrained.
enum class VertexConstraint : std::uint8_t {
  kFeatureNode,   ///< fixed
  kFeatureCurve,  ///< slides along its feature curve
  kSurface,       ///< slides on a feature or boundary surface
  kFree,          ///< interior
};

struct PlacedHexMesh {
  mesh::HexMesh mesh;                        ///< hexTag = T-mesh block index
  std::vector<VertexConstraint> constraint;  ///< per vertex
  /// Per vertex: the feature curve (kFeatureCurve) or feature surface (kSurface, invalid for a
  /// boundary patch without a feature surface) it is bound to.
  std::vector<core::FeatureCurveId> curve;
  std::vector<core::FeatureSurfaceId> surface;
  /// Grid points that no simplex of their element contained (placed at the nearest one);
  /// non-zero only through rounding at element borders.
  std::size_t offElement = 0;
};

/// With `refinement` (q refines a coarser quantization, grid_refinement.hpp), a grid point's
/// fraction along each running direction of its element is its fractional coarse position
/// (refinedFraction) instead of t/q: the fine mesh then subdivides each coarse cell where the
/// seamless map puts that cell.
PlacedHexMesh placeHexMesh(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                           const quant::Quantization& q, const HexConnectivity& connectivity,
                           const GridRefinement* refinement = nullptr);

}  // namespace flexhex::hex
