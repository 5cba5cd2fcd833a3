#pragma once
/// The T-mesh (motorcycle complex): a decomposition of the volume into blocks that are
/// parametric axis-aligned boxes, bounded by rectangular patches, bounded by arcs, bounded by
/// nodes (DESIGN §3.3, paper §3.2).
///
/// Everything a block knows about its boundary is keyed by *incidence* — a (block, position)
/// pair — not by element: a self-adjacent block (the same block on both sides of a patch, or
/// an arc/node met twice by one block) simply lists the element twice, at two positions in its
/// chart. Positions in a block chart identify boundary points uniquely because a block's chart
/// is injective on the closed box.

#include <array>
#include <cstdint>
#include <vector>

#include "flexhex/analysis/features.hpp"
#include "flexhex/core/transition.hpp"
#include "flexhex/core/transition_table.hpp"

namespace flexhex::tmesh {

using core::ArcId;
using core::BlockId;
using core::Direction;
using core::EdgeId;
using core::FaceId;
using core::NodeId;
using core::PatchId;
using core::Rational;
using core::TetId;
using core::Transition;
using core::Vec3Q;
using core::VertexId;

/// Node kinds (bit flags).
enum NodeFlag : std::uint8_t {
  kNodeFeature = 1,    ///< feature vertex or feature-curve break point
  kNodeSingular = 2,   ///< singular node (curve end or branch point)
  kNodeBoundary = 4,   ///< on the domain boundary
  kNodeTJunction = 8,  ///< an arc ends on the straight continuation of two others
  /// A feature-curve break only because a non-feature singular edge touches the curve
  /// (analysis::Features::isSingularBreak); also kNodeFeature.
  kNodeSingularBreak = 16,
};

struct Node {
  VertexId vertex;
  std::uint8_t flags = 0;
  std::vector<ArcId> arcs;
};

struct Arc {
  /// The embedding: vertices.size() == edges.size() + 1, from `from`'s vertex to `to`'s.
  std::vector<VertexId> vertices;
  std::vector<EdgeId> edges;
  NodeId from, to;
  /// Exact parametric length (unscaled).
  Rational length;
  /// Index of the singular edges the arc runs along (0: regular).
  int singularIndex = 0;
  bool onBoundary = false;
  core::FeatureCurveId featureCurve;  ///< invalid if the arc is not on a feature curve
  std::vector<PatchId> patches;       ///< incident patches, ascending
  [[nodiscard]] bool isSingular() const { return singularIndex != 0; }
  [[nodiscard]] bool isFeature() const { return featureCurve.isValid(); }
};

/// An arc on a patch side, with its orientation relative to the side's running direction.
struct SideArc {
  ArcId arc;
  bool forward = true;  ///< arc from→to runs along the side
};

struct Patch {
  std::vector<FaceId> faces;
  /// Half 0 and half 1 (the latter invalid for boundary patches).
  std::array<BlockId, 2> blocks{};
  /// Index of each half in its block's `patches`.
  std::array<std::uint32_t, 2> blockPatch{};
  /// chart(blocks[0]) → chart(blocks[1]); identity for boundary patches.
  Transition transition;
  /// In the patch frame (origin corner, running directions S and T as seen from half 0):
  /// side 0 at t = 0 and side 2 at t = H run along +S; side 3 at s = 0 and side 1 at s = W
  /// run along +T. Consistency: Σ side 0 = Σ side 2 and Σ side 1 = Σ side 3.
  std::array<std::vector<SideArc>, 4> sides;
  Rational width, height;                 ///< exact parametric W and H
  core::FeatureSurfaceId featureSurface;  ///< invalid if not on a feature surface
  [[nodiscard]] bool isBoundary() const { return !blocks[1].isValid(); }
};

/// A node met by a block, at a position of the block's chart.
struct BlockNode {
  NodeId node;
  Vec3Q position;
};

/// An arc met by a block: from/to index Block::nodes; `direction` is the arc's running
/// direction (from → to) in the block chart.
struct BlockArc {
  ArcId arc;
  std::uint32_t from = 0, to = 0;
  Direction direction;
};

/// A patch half met by a block: on box side `side` (outward normal), with the patch frame's
/// origin corner (index into Block::nodes) and running directions in the block chart.
struct BlockPatch {
  PatchId patch;
  std::uint8_t half = 0;
  Direction side;
  std::uint32_t corner = 0;
  Direction dirS, dirT;
};

/// Box edge k runs along axis k / 4; bit 0 of k % 4 selects min/max of axis (k/4 + 1) % 3,
/// bit 1 that of axis (k/4 + 2) % 3. Box corner c has bit a set if it is at the max of axis a.
inline constexpr int kBoxEdges = 12;
inline constexpr int kBoxCorners = 8;

struct Block {
  std::vector<TetId> tets;
  Vec3Q boxMin, boxMax;  ///< in the block chart
  std::vector<BlockNode> nodes;
  std::vector<BlockArc> arcs;
  std::vector<BlockPatch> patches;
  std::array<std::uint32_t, kBoxCorners> corners{};  ///< indices into nodes
  /// Arcs (indices into arcs) along each box edge, ordered from min to max coordinate.
  std::array<std::vector<std::uint32_t>, kBoxEdges> boxEdges;
  /// Patches (indices into patches) on each box side, indexed by Direction::index().
  std::array<std::vector<std::uint32_t>, 6> boxSides;
};

/// Hard cases found during construction.
struct TMeshDiagnostics {
  std::vector<BlockId> toroidalBlocks;      ///< no transition-free chart exists
  std::vector<BlockId> selfAdjacentBlocks;  ///< a patch, arc or node met twice by the block
  std::size_t closedArcsSplit = 0;          ///< arc loops without nodes that got a node
};

struct TMesh {
  core::IdVector<NodeId, Node> nodes;
  core::IdVector<ArcId, Arc> arcs;
  core::IdVector<PatchId, Patch> patches;
  core::IdVector<BlockId, Block> blocks;

  // Embedding into the tet mesh, both ways.
  core::IdVector<VertexId, NodeId> nodeOfVertex;
  core::IdVector<EdgeId, ArcId> arcOfEdge;
  core::IdVector<FaceId, PatchId> patchOfFace;
  core::IdVector<TetId, BlockId> blockOfTet;
  /// chart(t) → chart(blockOfTet[t]), stored compactly (a rotation index and a translation
  /// slot per tet; `tetToBlock[t]` builds the Transition).
  core::TransitionTable<TetId> tetToBlock;
  /// For every patch face: its half-face on the side of the patch's half 0.
  core::IdVector<FaceId, core::HalfFaceId> side0HalfFace;

  TMeshDiagnostics diagnostics;
};

}  // namespace flexhex::tmesh
