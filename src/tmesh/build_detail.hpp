#pragma once
// Internal state shared by the T-mesh construction steps.

#include <string>
#include <vector>

#include "flexhex/core/error.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"

namespace flexhex::tmesh::detail {

struct BuildContext {
  const mesh::SeamlessMap& map;
  const analysis::MapAnalysis& analysis;
  const BuildOptions& options;
  TMesh& tm;

  /// Wall facets and boundary faces.
  core::IdVector<FaceId, std::uint8_t> isWall;
  /// Edges where the wall sheets meet other than as one flat sheet (the arc edges).
  core::IdVector<EdgeId, std::uint8_t> isArcEdge;
  /// For every wall face: its half-face on half 0 of its patch.
  core::IdVector<FaceId, core::HalfFaceId> side0HalfFace;
  /// For every arc: exact parametric length before each of its edges.
  core::IdVector<ArcId, std::vector<Rational>> arcPrefix;

  [[nodiscard]] const mesh::TetMesh& mesh() const { return map.mesh; }
  /// Position of vertex v (a corner of t) in the chart of t's block.
  [[nodiscard]] Vec3Q positionInBlock(TetId t, VertexId v) const {
    return tm.tetToBlock.apply(t, map.param(t, v));
  }
  [[nodiscard]] std::string edgeName(EdgeId e) const;
  [[nodiscard]] std::string faceName(FaceId f) const;
  [[noreturn]] void fail(core::ErrorCode code, const std::string& message) const;
};

/// Step 1: blocks, their transition-free charts and boxes.
void buildBlocks(BuildContext& ctx);
/// Step 2: classify wall edges, group wall faces into patches.
void buildPatches(BuildContext& ctx);
/// Step 3: nodes and arcs.
void buildArcsAndNodes(BuildContext& ctx);
/// Step 4: per-block incidences, box corners/edges/sides, patch frames, sides, transitions.
void buildIncidences(BuildContext& ctx);

/// Lexicographic order of exact points (for maps keyed by position).
struct Vec3QLess {
  bool operator()(const Vec3Q& a, const Vec3Q& b) const {
    for (int i = 0; i < 3; ++i) {
      const int c = cmp(a[i], b[i]);
      if (c != 0) return c < 0;
    }
    return false;
  }
};

}  // namespace flexhex::tmesh::detail
