#pragma once
/// Surface fitting after untangling: pulls boundary hex vertices onto input surface points the
/// hex mesh's boundary does not reach (issue #11 item 6).
///
/// Every boundary vertex of a placed mesh lies on the input surface, yet the boundary quads
/// can cut across it: where a flexible layout collapsed a thin boundary patch (its quads span
/// from one feature curve to a surface beyond the other one), and at convex vertices and creases
/// of a coarsely faceted input that no hex vertex sits on. The input → output distance there is
/// a fixed fraction of the local hex size, independent of how the vertices slide.
///
/// The pass looks at the input's boundary vertices, worst first: for one whose distance to the
/// hex boundary exceeds `threshold` × the local boundary edge length, the nearest movable
/// boundary vertex (a surface vertex, not a feature-curve vertex or node) within
/// `searchRadius` edge lengths is moved onto it — it stays on the input surface — and the move
/// is kept only if
///  - every hex around the vertex stays certified positive (hex/jacobian_certificate.hpp) and
///    keeps a scaled Jacobian of at least min(its value before, minScaledJacobian), and
///  - the boundary quads around it, sampled, end up closer to the input surface than the
///    distance the move removes (so the move lowers the local two-sided distance).
/// Each hex vertex moves at most once. This is a greedy local repair, not an optimisation of
/// the distance: it helps where one vertex can reach the missing point.

#include <cstddef>
#include <string>
#include <vector>

#include "flexhex/hex/feature_projection.hpp"
#include "flexhex/hex/placement.hpp"
#include "flexhex/hex/surface_distance.hpp"

namespace flexhex::hex {

struct SurfaceFitOptions {
  /// Input vertices farther than this × the local boundary edge length from the hex boundary
  /// are candidates.
  double threshold = 0.05;
  /// A vertex is pulled only from at most this many local edge lengths away.
  double searchRadius = 1.0;
  /// Hexes around a moved vertex keep at least min(their scaled Jacobian before, this). Low,
  /// because the caller re-optimises the mesh around the moved vertices (pipeline: they are
  /// pinned and the untangler's quality phases run again), and keeps the result only if the
  /// mesh's minimum stays at least min(its minimum before, keepMinScaledJacobian).
  double minScaledJacobian = 0.02;
  double keepMinScaledJacobian = 0.5;
  /// The caller's re-optimisation moves only the vertices of the hexes within this many
  /// layers (through shared vertices) of the moved vertices; the rest of the mesh stays as it
  /// is. Wide, because where the first untangler run left a good placement alone (every hex
  /// ≥ its quality threshold) this run is the only smoothing the region gets: with 3 layers
  /// the mean SJ of such meshes ended up to 0.014 lower than with the old whole-mesh re-run,
  /// with 12 within 0.002 of it (2017_femur-shell0, n12c, s09c @ 10⁴).
  int reimproveRings = 12;
};

struct SurfaceFitReport {
  std::size_t candidates = 0;  ///< input vertices farther than the threshold
  std::size_t moved = 0;       ///< hex vertices moved onto one
  std::size_t rejected = 0;    ///< candidates with a vertex in reach whose move was refused
  std::vector<mesh::HexMesh::VertexIndex> movedVertices;
  /// Set by the caller: the re-optimised mesh fell below the quality bound, so every move was
  /// undone (moved counts the moves made before that).
  bool reverted = false;
  /// Set by the caller with `reverted`: which check undid the moves.
  std::string revertReason;
  double seconds = 0;
};

/// Runs the pass on `placed` (positions updated in place; constraints unchanged).
/// `input` is the input's boundary surface (boundaryTriangles of its tet mesh).
SurfaceFitReport fitSurface(PlacedHexMesh& placed, const std::vector<Triangle>& input,
                            const SurfaceFitOptions& options = {});
/// The same with `placed.mesh`'s boundaryQuads already known.
SurfaceFitReport fitSurface(PlacedHexMesh& placed, const std::vector<Quad>& quads,
                            const std::vector<Triangle>& input,
                            const SurfaceFitOptions& options = {});

}  // namespace flexhex::hex
