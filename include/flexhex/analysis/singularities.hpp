#pragma once
/// Singular edges, curves and nodes of a seamless map (DESIGN §3.2, paper §3.1).
///
/// The index of an edge is counted in quarter turns: interior edges have total parametric
/// dihedral angle 2π + index·π/2 (valence 3 ↔ −1, valence 5 ↔ +1), boundary edges π +
/// index·π/2 (a convex 90° edge is −1, a concave 270° edge is +1).

#include <cstdint>
#include <vector>

#include "flexhex/analysis/transitions.hpp"
#include "flexhex/core/octahedral.hpp"

namespace flexhex::analysis {

using core::EdgeId;
using core::SingularCurveId;
using core::VertexId;

/// A maximal chain of singular edges with one index and one kind (interior/boundary) that
/// passes through no singular node.
struct SingularCurve {
  std::vector<EdgeId> edges;
  /// edges.size() + 1 vertices in chain order; for a closed curve front() == back().
  std::vector<VertexId> vertices;
  int index = 0;
  bool boundary = false;
  bool closed = false;
};

struct Singularities {
  /// Index per edge in quarter turns; 0 for regular edges.
  core::IdVector<EdgeId, std::int8_t> index;
  /// Total parametric dihedral angle per edge, in quarter turns (double; for reporting).
  core::IdVector<EdgeId, double> angleQuarterTurns;
  /// All singular edges, ascending.
  std::vector<EdgeId> edges;
  core::IdVector<SingularCurveId, SingularCurve> curves;
  core::IdVector<EdgeId, SingularCurveId> curveOfEdge;
  /// Vertices with ≥1 singular edge where curves end or branch (degree ≠ 2, or two edges of
  /// different index/kind).
  std::vector<VertexId> nodes;
  core::IdVector<VertexId, std::uint8_t> isNode;
  /// Singular edges whose parametric direction is not a principal axis.
  std::vector<EdgeId> unaligned;
  /// Interior edges whose transition holonomy disagrees with the angle sum (should be none).
  std::vector<EdgeId> holonomyMismatch;

  [[nodiscard]] bool isSingular(EdgeId e) const { return index[e] != 0; }
};

/// Computes indices from parametric dihedral angles, checks them exactly against the
/// transition holonomy around each edge, and groups singular edges into curves and nodes.
Singularities computeSingularities(const mesh::SeamlessMap& map,
                                   const FaceTransitions& transitions);

/// The parametric direction of edge e (from edgeVertices(e)[0] to [1]) in the chart of tet t,
/// if it is a principal axis direction.
std::optional<core::Direction> edgeDirection(const mesh::SeamlessMap& map, EdgeId e, core::TetId t);

/// Parametric dihedral angle of tet t at its edge e, in t's chart, in quarter turns (double).
/// From the double parameters when an error bound shows they fix it to ~1e-6 quarter turns,
/// otherwise from exact face normals (slivers, far-off charts); see singularities.cpp.
double dihedralQuarterTurns(const mesh::SeamlessMap& map, core::TetId t, EdgeId e);

/// Holonomy of the transitions around an interior edge: the transition that maps the chart of
/// edgeFan(e)[0] to itself after one loop around e.
Transition edgeHolonomy(const mesh::SeamlessMap& map, const FaceTransitions& transitions, EdgeId e);

}  // namespace flexhex::analysis
