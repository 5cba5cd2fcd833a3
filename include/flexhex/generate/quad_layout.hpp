#pragma once
/// Exact seamless maps extruded from a planar quad layout: every quad × [0, h] is the box
/// [0,a]×[0,a]×[0,h] of its own chart. Two quads sharing an edge are glued by a rigid grid map
/// of their squares, so every transition is a quarter-turn rotation about w plus an integer
/// translation and the map is exactly seamless by construction. An interior layout point met by
/// k quads becomes an interior singular edge chain of valence k (index k − 4); a boundary point
/// met by one quad a 90° boundary edge (index −1), by three quads a 270° one (index +1).
///
/// This is how the tests get interior singularity *pairs* (a valence-3 next to a valence-5
/// edge, or two valence-3 edges), which the single-sector prism of shapes.hpp cannot give.
///
/// Tet split: every grid cell of a quad is cut by its (0,0)–(1,1) diagonal into two triangles;
/// every triangle × one layer is a prism cut into 3 tets by the smallest-vertex-id rule (each
/// quadrilateral side of a prism is cut by the diagonal through its smallest vertex id), which
/// depends only on the side itself, so neighbouring prisms agree and the mesh is conforming.

#include <array>
#include <string>
#include <vector>

#include "flexhex/mesh/seamless_map.hpp"

namespace flexhex::generate {

/// A planar quad mesh: points in the object (x, y) plane and quads as 4 point indices in
/// counter-clockwise order. Quad corner 0 ↦ chart (0,0), 1 ↦ (a,0), 2 ↦ (a,a), 3 ↦ (0,a).
struct QuadLayout {
  std::vector<std::array<double, 2>> points;
  std::vector<std::array<int, 4>> quads;
  std::string name = "quad-layout";
};

struct ExtrusionOptions {
  /// Each quad is the parametric square [0,side]² (side ≥ 1), extruded to height ≥ 1 (in the
  /// object: z = w).
  int side = 1;
  int height = 1;
  /// Grid cells per unit length (≥ 1).
  int subdivision = 1;
  /// Walls = all boundary faces plus the vertical faces on quad sides: one block per quad.
  bool withWalls = false;
  /// With walls: whether the vertical faces on quad sides u = const (chart u = 0 or side) and
  /// v = const are walls. Leaving out one direction merges quads into longer blocks where the
  /// layout allows it (e.g. gridLayout rows), as a motorcycle complex would trace them.
  bool wallsAtConstU = true;
  bool wallsAtConstV = true;
  /// Explicit features: the boundary faces, the vertical edges at boundary points not met by
  /// exactly two quads (parametric corners), the boundary edges of the top and bottom faces and
  /// the vertices where those meet.
  bool withFeatures = false;
};

/// Extrudes `layout`. Throws core::Error(kInvalidArgument) for bad options, a quad naming a
/// missing point or repeating one, an edge used by more than two quads or twice in the same
/// direction (non-manifold or inconsistently oriented layout), a quad that is not strictly
/// convex and counter-clockwise, or a size too large for 32-bit ids.
mesh::SeamlessMap extrudeQuadLayout(const QuadLayout& layout, const ExtrusionOptions& options);

/// Two regular polygons with `valenceA` and `valenceB` sides (each 3..6), side length 2, glued
/// along one edge, each cut into quads at its centre and edge midpoints. The centres become
/// interior singular points of valence A and B, two quad edges apart (through the midpoint of
/// the shared edge, a regular interior point). The boundary has (A − 2) + (B − 2) corners met
/// by one quad (90° edges); the two ends of the shared edge are flat boundary points. (3, 5) is
/// a valence-3/5 pair in a domain with 4 corners, whose singularities may cancel; (3, 3) is a
/// pair that would form index −2 if merged.
QuadLayout singularPairLayout(int valenceA, int valenceB);

/// A grid of nx × ny unit squares (side 2 in the object) with the listed cells (column, row)
/// left out. A left-out cell not touching the grid's border becomes a tunnel through the
/// extruded solid (genus +1; its four corners are 270° boundary edges, index +1); one on the
/// border a notch. Throws core::Error(kInvalidArgument) for sizes < 1, cells outside the grid,
/// or a layout that is not a manifold (two left-out cells meeting at a corner only, say).
QuadLayout gridLayout(int nx, int ny, const std::vector<std::array<int, 2>>& holes);

/// `tunnels` tunnels side by side: a (2·tunnels + 1) × 3 grid with cells (2i + 1, 1) left out
/// (genus = tunnels, only boundary singular edges).
QuadLayout tunnelsLayout(int tunnels);

/// A square ring of four trapezoids around a square hole (a solid torus): every layout point
/// is met by two quads, so the map has no singular edge at all inside and the boundary's only
/// singular edges are the four rim circles (90°). Along the ring the blocks may shrink to
/// length 0 one by one: the smallest valid rings are 3 hexes long.
QuadLayout ringLayout();

/// A bar bent into a C whose two ends face each other across a one-cell gap: the border of a
/// (arm + 2) × 3 grid without its middle row's inner cells and without the bottom-middle cell,
/// so the ends are one cell apart in the object but far apart along the bar (arm ≥ 1).
QuadLayout bentBarLayout(int arm);

}  // namespace flexhex::generate
