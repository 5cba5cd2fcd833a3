#pragma once
/// Exact seamless maps of simple analytic shapes, built in memory: small synthetic inputs for
/// tests, benchmarks and examples whose singularities, walls and blocks are known in advance.
///
/// Every map returned here satisfies, exactly:
/// - every tet has positive parametric volume (exact) and positive object volume (double);
/// - it is seamless: across every interior face the two tets' corner parameters differ by
///   u' = R·u + t with R ∈ Oct and an integer-or-rational t;
/// - walls and explicit features are sorted and unique; `exactSyntax` is true and
///   `hasWallSection` is true iff walls or features were requested (so that formatHexex and
///   parseHexex round-trip the map exactly); `source` names the shape ("generated:…").
///
/// Tet split: every unit grid cell (a cube in its chart) is split into the 6 Kuhn (Freudenthal)
/// tets around its main diagonal from the cell's minimum to its maximum corner. Each square
/// side of a cell is then cut by the diagonal joining its own minimum and maximum corners, a
/// rule that depends only on the square, so the cells on both sides of a square cut it the same
/// way and the mesh is conforming without any parity bookkeeping.
///
/// Singular edges (index in quarter turns: parametric angle / 90° − 4 for interior edges,
/// − 2 for boundary edges; DESIGN §3.2):
///
/// | shape               | interior singular edges               | boundary singular edges      |
/// |---------------------|---------------------------------------|------------------------------|
/// | box nx×ny×nz        | none                                  | the 12 box edges: 90°,       |
/// |                     |                                       | index −1 (chains of nx, ny   |
/// |                     |                                       | or nz tet edges)             |
/// | singularPrism k     | the central chain on the w axis:      | k vertical outer corner      |
/// | (side a, height h,  | h·s tet edges, angle k·90°,           | edges at (a, a) (h·s tet     |
/// | subdivision s)      | index k − 4: k=3 → −1, k=4 → none     | edges each) and the 4k sides |
/// |                     | (regular), k=5 → +1, k=6 → +2         | of the top and bottom faces  |
/// |                     |                                       | (a·s tet edges each): 90°,   |
/// |                     |                                       | index −1                     |
///
/// All other edges are regular (interior 360°, boundary 180°).

#include <vector>

#include "flexhex/core/rational.hpp"
#include "flexhex/mesh/seamless_map.hpp"

namespace flexhex::generate {

struct BoxOptions {
  /// Number of unit cells along x/u, y/v, z/w; each ≥ 1.
  int nx = 1;
  int ny = 1;
  int nz = 1;
  /// Parameter = scale · object position; must be > 0.
  core::Rational scale{1};
  /// Walls = all boundary faces plus the faces on the internal planes below.
  bool withWalls = false;
  /// Integer object coordinates of internal wall planes u = c (resp. v, w), each strictly inside
  /// the box (0 < c < nx). Repeats are allowed. Non-empty lists require withWalls.
  std::vector<int> wallPlanesU;
  std::vector<int> wallPlanesV;
  std::vector<int> wallPlanesW;
  /// Explicit features: the 8 corner vertices, the tet edges on the 12 box edges, all boundary
  /// faces.
  bool withFeatures = false;
};

/// The box [0,nx]×[0,ny]×[0,nz] (object coordinates = integer grid) with the map
/// u = scale · x (one chart, every transition is the identity). Vertex (i, j, k) has id
/// i + (nx+1)·(j + (ny+1)·k); 6·nx·ny·nz tets. Blocks implied by the walls:
/// (|U|+1)(|V|+1)(|W|+1) for the distinct planes U, V, W. Throws core::Error(kInvalidArgument)
/// for a size < 1, a scale ≤ 0, a plane outside (0, n), planes without withWalls, or a box too
/// large for 32-bit ids.
mesh::SeamlessMap box(const BoxOptions& options);

struct PrismOptions {
  /// Number k of quarter-turn sectors around the central edge chain: 3, 4, 5 or 6.
  int valence = 3;
  /// Each sector is the parametric quadrant [0,side]×[0,side]×[0,height] in its own chart.
  int side = 2;
  int height = 2;
  /// Grid cells per unit length (≥ 1); the generator refines further by itself if a tet would
  /// have non-positive object volume (it does not for the supported valences at s = 1).
  int subdivision = 1;
  /// Walls = all boundary faces plus the sector sides (u = 0 or v = 0 in a sector chart), which
  /// cut the prism into k blocks, one per sector.
  bool withWalls = false;
  /// Explicit features: the boundary faces, the boundary tet edges of parametric angle 90°
  /// (vertical outer corner edges at (side, side) and the edges around the top and bottom
  /// faces) and the 2k corner vertices where three of those meet.
  bool withFeatures = false;
};

/// k sectors around a central edge chain on the w axis. Sector i (0 ≤ i < k) is the quadrant
/// [0,a]×[0,a]×[0,h] of its own chart, cut into grid cells of size 1/s and Kuhn tets; every
/// tet stores its corners in its sector's chart. Sector i's side u = 0 is glued to sector
/// (i+1) mod k's side v = 0 (shared mesh vertices) with the transition chart i → chart i+1
/// (u, v, w) ↦ (v, −u, w), a quarter turn about −w; going once around the central chain the
/// parametric angle is k·90°. Object space: the chart point with polar coordinates (r, θ),
/// θ ∈ [0, π/2], of sector i goes to (r cos φ, r sin φ, w) with φ = 2π·i/k + θ·4/k, so the
/// sectors tile a full turn around the z axis. Interior faces with a non-identity transition:
/// exactly the 2·k·a·h·s² faces on sector sides. Throws core::Error(kInvalidArgument) for a
/// valence outside 3..6, a side, height or subdivision < 1, or a prism too large for 32-bit
/// ids.
mesh::SeamlessMap singularPrism(const PrismOptions& options);

}  // namespace flexhex::generate
