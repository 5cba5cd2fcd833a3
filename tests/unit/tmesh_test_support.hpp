#pragma once
// Shared support for the T-mesh unit tests (test_tmesh*.cpp): building a complex from a
// synthetic map, locating its elements by object position, and checking the invariants that
// every complex built from walls must satisfy.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "flexhex/tmesh/validate.hpp"
#include "synthetic_maps.hpp"

namespace tmesh_test {

using flexhex::analysis::MapAnalysis;
using flexhex::core::ArcId;
using flexhex::core::Axis;
using flexhex::core::BlockId;
using flexhex::core::Direction;
using flexhex::core::EdgeId;
using flexhex::core::ErrorCode;
using flexhex::core::FaceId;
using flexhex::core::NodeId;
using flexhex::core::PatchId;
using flexhex::core::Rational;
using flexhex::core::Rotation;
using flexhex::core::TetId;
using flexhex::core::Transition;
using flexhex::core::Vec3d;
using flexhex::core::Vec3Q;
using flexhex::core::VertexId;
using flexhex::mesh::SeamlessMap;
using flexhex::mesh::TetMesh;
using flexhex::tmesh::Arc;
using flexhex::tmesh::Block;
using flexhex::tmesh::BlockPatch;
using flexhex::tmesh::Node;
using flexhex::tmesh::Patch;
using flexhex::tmesh::SideArc;
using flexhex::tmesh::TMesh;
namespace syn = flexhex::synthetic;
namespace tm = flexhex::tmesh;

struct Built {
  SeamlessMap map;
  MapAnalysis analysis;
  TMesh tm;
};

inline Built build(SeamlessMap map) {
  Built b;
  b.map = std::move(map);
  b.analysis = flexhex::analysis::analyzeMap(b.map);
  b.tm = tm::buildFromWalls(b.map, b.analysis);
  return b;
}

template <class T>
inline std::vector<T> sorted(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return v;
}

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

inline Vec3d centroid(const TetMesh& mesh, TetId t) {
  Vec3d c(0, 0, 0);
  for (VertexId v : mesh.tetVertices(t)) c += mesh.position(v) * 0.25;
  return c;
}

inline Vec3d centroid(const TetMesh& mesh, FaceId f) {
  Vec3d c(0, 0, 0);
  for (VertexId v : mesh.faceVertices(f)) c += mesh.position(v) * (1.0 / 3.0);
  return c;
}

inline Vec3Q exact(const Vec3d& p, const Rational& scale = 1) {
  return Vec3Q(Rational(p[0]) * scale, Rational(p[1]) * scale, Rational(p[2]) * scale);
}

/// Position of vertex v in the chart of block b (through any tet of b at v).
inline std::optional<Vec3Q> inBlock(const Built& b, BlockId block, VertexId v) {
  for (TetId t : b.map.mesh.vertexTets(v))
    if (b.tm.blockOfTet[t] == block) return b.tm.tetToBlock.apply(t, b.map.param(t, v));
  return std::nullopt;
}

inline std::vector<VertexId> nodeVertices(const TMesh& t) {
  std::vector<VertexId> out;
  for (const Node& n : t.nodes) out.push_back(n.vertex);
  return sorted(out);
}

inline NodeId nodeAt(const Built& b, const Vec3d& p) {
  const VertexId v = syn::vertexAt(b.map.mesh, p);
  EXPECT_TRUE(v.isValid()) << p;
  return v.isValid() ? b.tm.nodeOfVertex[v] : NodeId::invalid();
}

inline BlockId blockWhere(const Built& b, const std::function<bool(const Vec3d&)>& region) {
  for (TetId t : b.map.mesh.tets())
    if (region(centroid(b.map.mesh, t))) return b.tm.blockOfTet[t];
  return BlockId::invalid();
}

/// The single transition tetToBlock takes on all tets of a block (the test inputs all have one
/// chart per block region); fails the test if the tets disagree.
inline Transition blockChartOf(const Built& b, BlockId block) {
  const Block& bl = b.tm.blocks[block];
  EXPECT_FALSE(bl.tets.empty());
  if (bl.tets.empty()) return Transition::identity();
  const Transition first = b.tm.tetToBlock[bl.tets.front()];
  for (TetId t : bl.tets) EXPECT_EQ(b.tm.tetToBlock[t], first) << "tet " << t;
  return first;
}

/// Axis-aligned bounding box of points.
inline std::pair<Vec3Q, Vec3Q> bbox(const std::vector<Vec3Q>& pts) {
  Vec3Q lo = pts.front(), hi = pts.front();
  for (const Vec3Q& p : pts) {
    for (std::size_t i = 0; i < 3; ++i) {
      if (p[i] < lo[i]) lo[i] = p[i];
      if (p[i] > hi[i]) hi[i] = p[i];
    }
  }
  return {lo, hi};
}

/// The 8 corners of an object-space box, mapped by `to`.
inline std::vector<Vec3Q> boxCornersMapped(const Vec3Q& lo, const Vec3Q& hi, const Transition& to) {
  std::vector<Vec3Q> out;
  for (int c = 0; c < 8; ++c) {
    Vec3Q p;
    for (std::size_t a = 0; a < 3; ++a) p[a] = (c >> a) & 1 ? hi[a] : lo[a];
    out.push_back(to.apply(p));
  }
  return out;
}

/// Checks that hold for every T-mesh, recomputed here from the raw arrays (not via validate):
/// the report is clean, the embedding maps agree, every patch half points back, the Euler
/// characteristic of a ball.
inline void expectSound(const Built& b) {
  const tm::ValidationReport r = tm::validate(b.map, b.analysis, b.tm);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.count, 0u);
  for (const std::string& p : r.problems) ADD_FAILURE() << p;
  EXPECT_NO_THROW(tm::validateOrThrow(b.map, b.analysis, b.tm));

  const TMesh& t = b.tm;
  const TetMesh& mesh = b.map.mesh;
  std::size_t tets = 0;
  for (BlockId bl : t.blocks.ids()) {
    for (TetId tet : t.blocks[bl].tets) {
      ++tets;
      EXPECT_EQ(t.blockOfTet[tet], bl);
    }
  }
  EXPECT_EQ(tets, mesh.numTets());
  for (NodeId n : t.nodes.ids()) EXPECT_EQ(t.nodeOfVertex[t.nodes[n].vertex], n);
  std::size_t nodeVerticesSeen = 0;
  for (VertexId v : mesh.vertices()) nodeVerticesSeen += t.nodeOfVertex[v].isValid();
  EXPECT_EQ(nodeVerticesSeen, t.nodes.size());
  std::size_t arcEdges = 0;
  for (ArcId a : t.arcs.ids()) {
    const Arc& arc = t.arcs[a];
    arcEdges += arc.edges.size();
    for (EdgeId e : arc.edges) EXPECT_EQ(t.arcOfEdge[e], a);
    EXPECT_EQ(t.nodes[arc.from].vertex, arc.vertices.front());
    EXPECT_EQ(t.nodes[arc.to].vertex, arc.vertices.back());
    EXPECT_TRUE(std::is_sorted(arc.patches.begin(), arc.patches.end()));
    EXPECT_GE(arc.patches.size(), 2u);
    // Node incidence lists name the arc.
    const auto& fa = t.nodes[arc.from].arcs;
    EXPECT_NE(std::find(fa.begin(), fa.end(), a), fa.end());
  }
  std::size_t arcEdgesSeen = 0;
  for (EdgeId e : mesh.edges()) arcEdgesSeen += t.arcOfEdge[e].isValid();
  EXPECT_EQ(arcEdgesSeen, arcEdges);
  std::size_t patchFaces = 0;
  for (PatchId p : t.patches.ids()) {
    const Patch& patch = t.patches[p];
    patchFaces += patch.faces.size();
    for (FaceId f : patch.faces) {
      EXPECT_EQ(t.patchOfFace[f], p);
      EXPECT_EQ(mesh.isBoundary(f), patch.isBoundary());
    }
    for (int h = 0; h < (patch.isBoundary() ? 1 : 2); ++h) {
      const auto uh = static_cast<std::size_t>(h);
      ASSERT_TRUE(patch.blocks[uh].isValid());
      const BlockPatch& bp = t.blocks[patch.blocks[uh]].patches[patch.blockPatch[uh]];
      EXPECT_EQ(bp.patch, p);
      EXPECT_EQ(bp.half, h);
    }
    if (patch.isBoundary()) {
      EXPECT_TRUE(patch.transition.isIdentity());
    }
  }
  std::size_t wallFaces = 0;
  for (FaceId f : mesh.faces()) wallFaces += t.patchOfFace[f].isValid();
  EXPECT_EQ(wallFaces, patchFaces);
  // Walls = boundary ∪ map.walls.
  std::set<FaceId> walls(b.map.walls.begin(), b.map.walls.end());
  for (FaceId f : mesh.faces())
    EXPECT_EQ(t.patchOfFace[f].isValid(), mesh.isBoundary(f) || walls.count(f) > 0) << f;
  EXPECT_EQ(static_cast<long>(t.nodes.size()) - static_cast<long>(t.arcs.size()) +
                static_cast<long>(t.patches.size()) - static_cast<long>(t.blocks.size()),
            1L);
  EXPECT_TRUE(t.diagnostics.toroidalBlocks.empty());
  EXPECT_TRUE(t.diagnostics.selfAdjacentBlocks.empty());
  EXPECT_EQ(t.diagnostics.closedArcsSplit, 0u);
}

/// Counts of a built T-mesh, for compact comparison.
struct Counts {
  std::size_t nodes, arcs, patches, blocks;
  friend bool operator==(const Counts&, const Counts&) = default;
  friend std::ostream& operator<<(std::ostream& os, const Counts& c) {
    return os << c.nodes << "/" << c.arcs << "/" << c.patches << "/" << c.blocks;
  }
};
inline Counts countsOf(const TMesh& t) {
  return {t.nodes.size(), t.arcs.size(), t.patches.size(), t.blocks.size()};
}

/// The object axis along which an arc runs (from its end vertices), or −1.
inline int arcAxis(const Built& b, const Arc& arc) {
  const Vec3d d =
      b.map.mesh.position(arc.vertices.back()) - b.map.mesh.position(arc.vertices.front());
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (d[static_cast<std::size_t>(i)] == 0.0) continue;
    if (axis >= 0) return -1;
    axis = i;
  }
  return axis;
}

inline SeamlessMap wallBox(int nx, int ny, int nz, const Rational& scale,
                           std::vector<int> planesU = {}, std::vector<int> planesV = {}) {
  flexhex::generate::BoxOptions o;
  o.nx = nx;
  o.ny = ny;
  o.nz = nz;
  o.scale = scale;
  o.withWalls = true;
  o.wallPlanesU = std::move(planesU);
  o.wallPlanesV = std::move(planesV);
  return flexhex::generate::box(o);
}

/// Box 2×2×1 with the wall plane u = 1 everywhere and the plane v = 1 only for u > 1.
inline SeamlessMap halfPlaneBox() {
  SeamlessMap map = wallBox(2, 2, 1, 1);
  std::vector<FaceId> walls = syn::planeFaces(map.mesh, 0, 1);
  const auto half = syn::planeFaces(map.mesh, 1, 1, [](const Vec3d& p) { return p[0] > 1; });
  walls.insert(walls.end(), half.begin(), half.end());
  syn::setWalls(map, walls);
  return map;
}

}  // namespace tmesh_test
