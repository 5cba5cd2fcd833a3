// T-mesh construction from walls (tmesh::buildFromWalls) and its validation (tmesh::validate) on
// small synthetic maps. Expected counts are derived from the wall layout of each input:
// - nodes: box corners, and every point where a wall sheet's border meets another arc;
// - arcs: box edges and wall-sheet borders, split at nodes;
// - patches: the boundary sides and interior sheets, split wherever another sheet meets them;
// - blocks: the cells cut out by the walls.
// For every (contractible) input the complex must also satisfy V − E + F − C = 1.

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

namespace {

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

Built build(SeamlessMap map) {
  Built b;
  b.map = std::move(map);
  b.analysis = flexhex::analysis::analyzeMap(b.map);
  b.tm = tm::buildFromWalls(b.map, b.analysis);
  return b;
}

template <class T>
std::vector<T> sorted(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return v;
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

Vec3d centroid(const TetMesh& mesh, TetId t) {
  Vec3d c(0, 0, 0);
  for (VertexId v : mesh.tetVertices(t)) c += mesh.position(v) * 0.25;
  return c;
}

Vec3d centroid(const TetMesh& mesh, FaceId f) {
  Vec3d c(0, 0, 0);
  for (VertexId v : mesh.faceVertices(f)) c += mesh.position(v) * (1.0 / 3.0);
  return c;
}

Vec3Q exact(const Vec3d& p, const Rational& scale = 1) {
  return Vec3Q(Rational(p[0]) * scale, Rational(p[1]) * scale, Rational(p[2]) * scale);
}

/// Position of vertex v in the chart of block b (through any tet of b at v).
std::optional<Vec3Q> inBlock(const Built& b, BlockId block, VertexId v) {
  for (TetId t : b.map.mesh.vertexTets(v))
    if (b.tm.blockOfTet[t] == block) return b.tm.tetToBlock[t].apply(b.map.param(t, v));
  return std::nullopt;
}

std::vector<VertexId> nodeVertices(const TMesh& t) {
  std::vector<VertexId> out;
  for (const Node& n : t.nodes) out.push_back(n.vertex);
  return sorted(out);
}

NodeId nodeAt(const Built& b, const Vec3d& p) {
  const VertexId v = syn::vertexAt(b.map.mesh, p);
  EXPECT_TRUE(v.isValid()) << p;
  return v.isValid() ? b.tm.nodeOfVertex[v] : NodeId::invalid();
}

BlockId blockWhere(const Built& b, const std::function<bool(const Vec3d&)>& region) {
  for (TetId t : b.map.mesh.tets())
    if (region(centroid(b.map.mesh, t))) return b.tm.blockOfTet[t];
  return BlockId::invalid();
}

/// The single transition tetToBlock takes on all tets of a block (the test inputs all have one
/// chart per block region); fails the test if the tets disagree.
Transition blockChartOf(const Built& b, BlockId block) {
  const Block& bl = b.tm.blocks[block];
  EXPECT_FALSE(bl.tets.empty());
  if (bl.tets.empty()) return Transition::identity();
  const Transition first = b.tm.tetToBlock[bl.tets.front()];
  for (TetId t : bl.tets) EXPECT_EQ(b.tm.tetToBlock[t], first) << "tet " << t;
  return first;
}

/// Axis-aligned bounding box of points.
std::pair<Vec3Q, Vec3Q> bbox(const std::vector<Vec3Q>& pts) {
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
std::vector<Vec3Q> boxCornersMapped(const Vec3Q& lo, const Vec3Q& hi, const Transition& to) {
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
void expectSound(const Built& b) {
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
Counts countsOf(const TMesh& t) {
  return {t.nodes.size(), t.arcs.size(), t.patches.size(), t.blocks.size()};
}

/// The object axis along which an arc runs (from its end vertices), or −1.
int arcAxis(const Built& b, const Arc& arc) {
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

SeamlessMap wallBox(int nx, int ny, int nz, const Rational& scale, std::vector<int> planesU = {},
                    std::vector<int> planesV = {}) {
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

}  // namespace

// ---- single block
// --------------------------------------------------------------------------------

TEST(TMeshBuild, BoxWithBoundaryWallsIsOneBlock) {
  struct Case {
    std::array<int, 3> n;
    Rational scale;
  };
  for (const Case& c : {Case{{1, 1, 1}, Rational(1)}, Case{{2, 3, 1}, Rational(3, 2)}}) {
    SCOPED_TRACE(testing::Message()
                 << c.n[0] << "x" << c.n[1] << "x" << c.n[2] << " scale " << c.scale);
    const Built b = build(wallBox(c.n[0], c.n[1], c.n[2], c.scale));
    const TMesh& t = b.tm;
    const TetMesh& mesh = b.map.mesh;
    expectSound(b);
    EXPECT_EQ(countsOf(t), (Counts{8, 12, 6, 1}));
    const std::array<Rational, 3> len{c.scale * c.n[0], c.scale * c.n[1], c.scale * c.n[2]};
    auto isExtreme = [&](double x, std::size_t a) { return x == 0.0 || x == c.n[a]; };

    // Nodes: the 8 corners (feature vertices, singular nodes, on the boundary; no T-junction).
    const std::vector<VertexId> corners = syn::verticesWhere(mesh, [&](const Vec3d& p) {
      return isExtreme(p[0], 0) && isExtreme(p[1], 1) && isExtreme(p[2], 2);
    });
    EXPECT_EQ(nodeVertices(t), corners);
    for (const Node& n : t.nodes) {
      EXPECT_EQ(n.flags, tm::kNodeFeature | tm::kNodeSingular | tm::kNodeBoundary);
      EXPECT_EQ(n.arcs.size(), 3u);
    }

    // Arcs: the 12 box edges, of exact length n_axis · scale, singular −1, on a feature curve.
    std::array<int, 3> perAxis{0, 0, 0};
    for (const Arc& arc : t.arcs) {
      const int axis = arcAxis(b, arc);
      ASSERT_GE(axis, 0);
      const auto ua = static_cast<std::size_t>(axis);
      ++perAxis[ua];
      EXPECT_EQ(arc.length, len[ua]);
      EXPECT_EQ(arc.edges.size(), static_cast<std::size_t>(c.n[ua]));
      EXPECT_EQ(arc.singularIndex, -1);
      EXPECT_TRUE(arc.onBoundary);
      EXPECT_TRUE(arc.isFeature());
      EXPECT_EQ(arc.patches.size(), 2u);
      for (VertexId v : {arc.vertices.front(), arc.vertices.back()})
        EXPECT_TRUE(std::binary_search(corners.begin(), corners.end(), v));
    }
    EXPECT_EQ(perAxis, (std::array<int, 3>{4, 4, 4}));

    // Patches: the 6 sides, boundary, identity, 2 triangles per unit square.
    std::set<std::pair<int, double>> sides;
    for (PatchId p : t.patches.ids()) {
      const Patch& patch = t.patches[p];
      EXPECT_TRUE(patch.isBoundary());
      EXPECT_TRUE(patch.transition.isIdentity());
      EXPECT_EQ(patch.blocks[0], BlockId(0));
      EXPECT_TRUE(patch.featureSurface.isValid());
      const BlockPatch& bp = t.blocks[BlockId(0)].patches[patch.blockPatch[0]];
      const int k = static_cast<int>(bp.side.axis());
      const auto uk = static_cast<std::size_t>(k);
      const double plane = bp.side.isPositive() ? c.n[uk] : 0.0;
      sides.insert({k, plane});
      EXPECT_EQ(sorted(patch.faces), syn::planeFaces(mesh, k, plane));
      // The frame spans the side; W and H are its extents along S and T.
      const auto us = static_cast<std::size_t>(bp.dirS.axis());
      const auto ut = static_cast<std::size_t>(bp.dirT.axis());
      EXPECT_NE(us, uk);
      EXPECT_NE(ut, uk);
      EXPECT_NE(us, ut);
      EXPECT_EQ(patch.width, len[us]);
      EXPECT_EQ(patch.height, len[ut]);
      // Sides: each one box edge, placed as the frame says (identity chart: block position =
      // scale · object position).
      const Block& block = t.blocks[BlockId(0)];
      const Vec3Q origin = block.nodes[bp.corner].position;
      const Vec3Q S = bp.dirS.vector<Rational>() * patch.width;
      const Vec3Q T = bp.dirT.vector<Rational>() * patch.height;
      const std::array<std::pair<Vec3Q, Vec3Q>, 4> expectedEnds{{{origin, origin + S},
                                                                 {origin + S, origin + S + T},
                                                                 {origin + T, origin + T + S},
                                                                 {origin, origin + T}}};
      for (std::size_t s = 0; s < 4; ++s) {
        ASSERT_EQ(patch.sides[s].size(), 1u) << "side " << s;
        const SideArc& sa = patch.sides[s][0];
        const Arc& arc = t.arcs[sa.arc];
        const Vec3Q from = exact(mesh.position(t.nodes[arc.from].vertex), c.scale);
        const Vec3Q to = exact(mesh.position(t.nodes[arc.to].vertex), c.scale);
        const Vec3Q& start = sa.forward ? from : to;
        const Vec3Q& end = sa.forward ? to : from;
        EXPECT_EQ(start, expectedEnds[s].first) << "side " << s;
        EXPECT_EQ(end, expectedEnds[s].second) << "side " << s;
      }
    }
    EXPECT_EQ(sides.size(), 6u);

    // The block: all tets, one chart (the map's own), box = parameter bounding box.
    const Block& block = t.blocks[BlockId(0)];
    EXPECT_EQ(block.tets.size(), mesh.numTets());
    for (TetId tet : mesh.tets()) {
      EXPECT_EQ(t.blockOfTet[tet], BlockId(0));
      EXPECT_TRUE(t.tetToBlock[tet].isIdentity());
    }
    EXPECT_EQ(block.boxMin, Vec3Q(0, 0, 0));
    EXPECT_EQ(block.boxMax, Vec3Q(len[0], len[1], len[2]));
    EXPECT_EQ(block.nodes.size(), 8u);
    EXPECT_EQ(block.arcs.size(), 12u);
    EXPECT_EQ(block.patches.size(), 6u);
    for (int corner = 0; corner < tm::kBoxCorners; ++corner) {
      const auto& bn = block.nodes[block.corners[static_cast<std::size_t>(corner)]];
      Vec3d expected;
      for (std::size_t a = 0; a < 3; ++a) expected[a] = (corner >> a) & 1 ? c.n[a] : 0.0;
      EXPECT_EQ(mesh.position(t.nodes[bn.node].vertex), expected) << "corner " << corner;
      EXPECT_EQ(bn.position, exact(expected, c.scale));
    }
    for (int k = 0; k < tm::kBoxEdges; ++k) {
      const auto& list = block.boxEdges[static_cast<std::size_t>(k)];
      ASSERT_EQ(list.size(), 1u) << "box edge " << k;
      const tm::BlockArc& ba = block.arcs[list[0]];
      const std::size_t axis = static_cast<std::size_t>(k / 4);
      EXPECT_EQ(static_cast<std::size_t>(ba.direction.axis()), axis);
      const std::size_t a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      const Vec3d p = mesh.position(t.arcs[ba.arc].vertices.front());
      EXPECT_EQ(p[a1], (k & 1) ? c.n[a1] : 0.0) << "box edge " << k;
      EXPECT_EQ(p[a2], (k & 2) ? c.n[a2] : 0.0) << "box edge " << k;
    }
    for (int d = 0; d < Direction::kCount; ++d) {
      const auto& list = block.boxSides[static_cast<std::size_t>(d)];
      ASSERT_EQ(list.size(), 1u);
      EXPECT_EQ(block.patches[list[0]].side, Direction::fromIndex(d));
    }
    // Embedding.
    for (EdgeId e : mesh.edges()) {
      const auto& ev = mesh.edgeVertices(e);
      const Vec3d p = mesh.position(ev[0]), q = mesh.position(ev[1]);
      int fixed = 0;
      for (std::size_t a = 0; a < 3; ++a) fixed += p[a] == q[a] && isExtreme(p[a], a);
      EXPECT_EQ(t.arcOfEdge[e].isValid(), fixed >= 2) << "edge " << e;
    }
  }
}

// ---- two blocks ------------------------------------------------------------------------------

TEST(TMeshBuild, OnePlaneSplitsTheBoxIntoTwoBlocks) {
  // (nx, ny, nz, plane c, recharted): the right half x > c optionally gets the chart T(u).
  struct Case {
    int nx, ny, nz, c;
    bool recharted;
  };
  for (const Case& cs : {Case{2, 1, 1, 1, false}, Case{4, 1, 2, 2, true}, Case{3, 2, 1, 1, true}}) {
    SCOPED_TRACE(testing::Message() << cs.nx << "x" << cs.ny << "x" << cs.nz << " plane " << cs.c
                                    << " recharted " << cs.recharted);
    SeamlessMap map = wallBox(cs.nx, cs.ny, cs.nz, 1, {cs.c});
    const Transition T = cs.recharted ? syn::genericTransition() : Transition::identity();
    for (TetId t : map.mesh.tets())
      if (centroid(map.mesh, t)[0] > cs.c) syn::transformTet(map, t, T);
    const Built b = build(std::move(map));
    const TMesh& t = b.tm;
    const TetMesh& mesh = b.map.mesh;
    expectSound(b);
    // Nodes: 8 corners + the 4 corners of the plane's square. Arcs: 4 x-edges split in two,
    // 4 y- and 4 z-edges, 4 sides of the square. Patches: x-sides 2, the 4 others split in two,
    // the interior square.
    EXPECT_EQ(countsOf(t), (Counts{12, 20, 11, 2}));

    const std::vector<VertexId> planeCorners = syn::verticesWhere(mesh, [&](const Vec3d& p) {
      return p[0] == cs.c && (p[1] == 0 || p[1] == cs.ny) && (p[2] == 0 || p[2] == cs.nz);
    });
    ASSERT_EQ(planeCorners.size(), 4u);
    for (VertexId v : planeCorners) {
      ASSERT_TRUE(t.nodeOfVertex[v].isValid());
      // Two collinear feature/singular edges and one plane border: only "on the boundary".
      EXPECT_EQ(t.nodes[t.nodeOfVertex[v]].flags, tm::kNodeBoundary);
      EXPECT_EQ(t.nodes[t.nodeOfVertex[v]].arcs.size(), 4u);
    }
    for (const Node& n : t.nodes) EXPECT_EQ(n.flags & tm::kNodeTJunction, 0);

    // Arc lengths per object axis.
    std::map<int, std::multiset<Rational>> lengths;
    for (const Arc& arc : t.arcs) {
      const int axis = arcAxis(b, arc);
      ASSERT_GE(axis, 0);
      lengths[axis].insert(arc.length);
      const bool onPlane = b.map.mesh.position(arc.vertices.front())[0] == cs.c &&
                           b.map.mesh.position(arc.vertices.back())[0] == cs.c;
      EXPECT_EQ(arc.patches.size(), onPlane ? 3u : 2u);
      EXPECT_EQ(arc.singularIndex, onPlane ? 0 : -1);
    }
    EXPECT_EQ(lengths[0], (std::multiset<Rational>{cs.c, cs.c, cs.c, cs.c, cs.nx - cs.c,
                                                   cs.nx - cs.c, cs.nx - cs.c, cs.nx - cs.c}));
    EXPECT_EQ(lengths[1], (std::multiset<Rational>{cs.ny, cs.ny, cs.ny, cs.ny, cs.ny, cs.ny}));
    EXPECT_EQ(lengths[2], (std::multiset<Rational>{cs.nz, cs.nz, cs.nz, cs.nz, cs.nz, cs.nz}));

    // Blocks.
    const BlockId left = blockWhere(b, [&](const Vec3d& p) { return p[0] < cs.c; });
    const BlockId right = blockWhere(b, [&](const Vec3d& p) { return p[0] > cs.c; });
    ASSERT_TRUE(left.isValid() && right.isValid());
    ASSERT_NE(left, right);
    for (TetId tet : mesh.tets())
      EXPECT_EQ(t.blockOfTet[tet], centroid(mesh, tet)[0] < cs.c ? left : right);
    const Transition L = blockChartOf(b, left), R = blockChartOf(b, right);
    for (TetId tet : t.blocks[left].tets) EXPECT_EQ(t.tetToBlock[tet], L);
    for (TetId tet : t.blocks[right].tets) EXPECT_EQ(t.tetToBlock[tet], R);
    // Boxes: the object halves, in the block charts (left: L; right: T then R).
    const auto [lLo, lHi] = bbox(boxCornersMapped(Vec3Q(0, 0, 0), Vec3Q(cs.c, cs.ny, cs.nz), L));
    EXPECT_EQ(t.blocks[left].boxMin, lLo);
    EXPECT_EQ(t.blocks[left].boxMax, lHi);
    const auto [rLo, rHi] =
        bbox(boxCornersMapped(Vec3Q(cs.c, 0, 0), Vec3Q(cs.nx, cs.ny, cs.nz), T.then(R)));
    EXPECT_EQ(t.blocks[right].boxMin, rLo);
    EXPECT_EQ(t.blocks[right].boxMax, rHi);
    for (BlockId bl : {left, right}) {
      EXPECT_EQ(t.blocks[bl].nodes.size(), 8u);
      EXPECT_EQ(t.blocks[bl].arcs.size(), 12u);
      EXPECT_EQ(t.blocks[bl].patches.size(), 6u);
    }

    // The interior patch: the plane's faces, between the two blocks, with the transition
    // left chart → right chart = L⁻¹, then T, then R.
    std::vector<PatchId> interior;
    for (PatchId p : t.patches.ids())
      if (!t.patches[p].isBoundary()) interior.push_back(p);
    ASSERT_EQ(interior.size(), 1u);
    const Patch& patch = t.patches[interior[0]];
    EXPECT_EQ(sorted(patch.faces), syn::planeFaces(mesh, 0, cs.c));
    EXPECT_EQ(std::minmax(patch.blocks[0], patch.blocks[1]), std::minmax(left, right));
    const Transition leftToRight = L.inverse().then(T).then(R);
    EXPECT_EQ(patch.transition, patch.blocks[0] == left ? leftToRight : leftToRight.inverse());
    EXPECT_FALSE(patch.featureSurface.isValid());
    EXPECT_EQ(patch.width * patch.height, Rational(cs.ny * cs.nz));
    // Seen from the left block the patch is on the side +u (mapped by L); from the right on −u.
    const std::size_t hl = patch.blocks[0] == left ? 0 : 1;
    const BlockPatch& bpl = t.blocks[left].patches[patch.blockPatch[hl]];
    const BlockPatch& bpr = t.blocks[right].patches[patch.blockPatch[1 - hl]];
    EXPECT_EQ(bpl.side, L.apply(Direction(Axis::kU, true)));
    EXPECT_EQ(bpr.side, T.then(R).apply(Direction(Axis::kU, false)));
    // Half 1's frame is half 0's frame carried by the transition; both corners are one node.
    const Block& b0 = t.blocks[patch.blocks[0]];
    const Block& b1 = t.blocks[patch.blocks[1]];
    const BlockPatch& bp0 = b0.patches[patch.blockPatch[0]];
    const BlockPatch& bp1 = b1.patches[patch.blockPatch[1]];
    EXPECT_EQ(bp1.dirS, patch.transition.apply(bp0.dirS));
    EXPECT_EQ(bp1.dirT, patch.transition.apply(bp0.dirT));
    EXPECT_EQ(b1.nodes[bp1.corner].node, b0.nodes[bp0.corner].node);
    EXPECT_EQ(b1.nodes[bp1.corner].position, patch.transition.apply(b0.nodes[bp0.corner].position));
    // Each plane corner is where the vertex is in both block charts.
    for (VertexId v : planeCorners) {
      const auto pl = inBlock(b, left, v), pr = inBlock(b, right, v);
      ASSERT_TRUE(pl && pr);
      EXPECT_EQ(*pr, leftToRight.apply(*pl));
    }
  }
}

// ---- four blocks, T-junctions
// --------------------------------------------------------------------

TEST(TMeshBuild, TwoCrossingPlanesMakeFourBlocksWithoutTJunctions) {
  const Built b = build(wallBox(2, 2, 1, 1, {1}, {1}));
  const TMesh& t = b.tm;
  expectSound(b);
  // Nodes: 8 corners, 4 + 4 where the planes meet box edges, 2 ends of their crossing line.
  // Arcs: 8 x- and 8 y-edge halves, 4 z-edges, 6 + 6 plane borders, the crossing line.
  // Patches: x/y sides 2 each, top/bottom 4 each, each plane in two halves.
  EXPECT_EQ(countsOf(t), (Counts{18, 33, 20, 4}));
  for (const Node& n : t.nodes) EXPECT_EQ(n.flags & tm::kNodeTJunction, 0);
  for (const Block& bl : t.blocks) {
    EXPECT_EQ(bl.nodes.size(), 8u);
    EXPECT_EQ(bl.arcs.size(), 12u);
    EXPECT_EQ(bl.patches.size(), 6u);
    EXPECT_EQ(bl.boxMax - bl.boxMin, Vec3Q(1, 1, 1));
    for (const auto& list : bl.boxEdges) EXPECT_EQ(list.size(), 1u);
  }
  // The crossing line x = y = 1 is one arc of 4 patches (the plane halves).
  const NodeId lo = nodeAt(b, Vec3d(1, 1, 0)), hi = nodeAt(b, Vec3d(1, 1, 1));
  ASSERT_TRUE(lo.isValid() && hi.isValid());
  const EdgeId e = syn::edgeAt(b.map.mesh, Vec3d(1, 1, 0), Vec3d(1, 1, 1));
  const Arc& line = t.arcs[t.arcOfEdge[e]];
  EXPECT_EQ(std::minmax(line.from, line.to), std::minmax(lo, hi));
  EXPECT_EQ(line.patches.size(), 4u);
  for (PatchId p : line.patches) EXPECT_FALSE(t.patches[p].isBoundary());
  std::size_t interior = 0;
  for (const Patch& p : t.patches) {
    if (p.isBoundary()) continue;
    ++interior;
    EXPECT_NE(p.blocks[0], p.blocks[1]);
    EXPECT_TRUE(p.transition.isIdentity());
    EXPECT_EQ(p.faces.size(), 2u);
  }
  EXPECT_EQ(interior, 4u);
}

namespace {

/// Box 2×2×1 with the wall plane u = 1 everywhere and the plane v = 1 only for u > 1.
SeamlessMap halfPlaneBox() {
  SeamlessMap map = wallBox(2, 2, 1, 1);
  std::vector<FaceId> walls = syn::planeFaces(map.mesh, 0, 1);
  const auto half = syn::planeFaces(map.mesh, 1, 1, [](const Vec3d& p) { return p[0] > 1; });
  walls.insert(walls.end(), half.begin(), half.end());
  syn::setWalls(map, walls);
  return map;
}

}  // namespace

TEST(TMeshBuild, HalfPlaneEndingOnAWallMakesTJunctions) {
  const Built b = build(halfPlaneBox());
  const TMesh& t = b.tm;
  const TetMesh& mesh = b.map.mesh;
  expectSound(b);
  // Nodes: 8 corners; (1,0,z), (1,2,z) where u = 1 meets box edges; (2,1,z) where the half plane
  // meets box edges; (1,1,z) where it meets the plane u = 1: 16.
  // Arcs: box edges 8 (x halves) + 2 (y at x = 0) + 4 (y at x = 2, split) + 4 (z) = 18; borders
  // of u = 1: 2 + 2 (split at (1,1,z)) + 1 + 1; of the half plane: 3 + the T line: 28.
  // Patches: x = 0: 1, x = 2: 2, y = 0: 2, y = 2: 2, z = 0: 3, z = 1: 3, u = 1 halves: 2,
  // half plane: 1: 16.
  EXPECT_EQ(countsOf(t), (Counts{16, 28, 16, 3}));
  const NodeId t0 = nodeAt(b, Vec3d(1, 1, 0)), t1 = nodeAt(b, Vec3d(1, 1, 1));
  ASSERT_TRUE(t0.isValid() && t1.isValid());
  for (NodeId n : t.nodes.ids()) {
    const bool tj = n == t0 || n == t1;
    EXPECT_EQ((t.nodes[n].flags & tm::kNodeTJunction) != 0, tj)
        << "node at " << mesh.position(t.nodes[n].vertex);
  }
  EXPECT_EQ(t.nodes[t0].flags, tm::kNodeTJunction | tm::kNodeBoundary);

  const BlockId left = blockWhere(b, [](const Vec3d& p) { return p[0] < 1; });
  const BlockId lower = blockWhere(b, [](const Vec3d& p) { return p[0] > 1 && p[1] < 1; });
  const BlockId upper = blockWhere(b, [](const Vec3d& p) { return p[0] > 1 && p[1] > 1; });
  ASSERT_EQ((std::set<BlockId>{left, lower, upper}).size(), 3u);
  // The left block [0,1]×[0,2]×[0,1] sees the two T-nodes on its +u side (not as corners), the T
  // line as an extra arc, and two patches on that side.
  const Block& lb = t.blocks[left];
  EXPECT_EQ(lb.nodes.size(), 10u);
  EXPECT_EQ(lb.arcs.size(), 15u);
  EXPECT_EQ(lb.patches.size(), 7u);
  const Transition L = blockChartOf(b, left);
  const Direction plusU = L.apply(Direction(Axis::kU, true));
  const auto& tSide = lb.boxSides[static_cast<std::size_t>(plusU.index())];
  ASSERT_EQ(tSide.size(), 2u);
  std::set<BlockId> across;
  for (std::uint32_t i : tSide) {
    const Patch& p = t.patches[lb.patches[i].patch];
    EXPECT_FALSE(p.isBoundary());
    const BlockId other = p.blocks[0] == left ? p.blocks[1] : p.blocks[0];
    across.insert(other);
    const bool low = centroid(mesh, p.faces.front())[1] < 1;
    EXPECT_EQ(sorted(p.faces),
              syn::planeFaces(mesh, 0, 1, [&](const Vec3d& q) { return (q[1] < 1) == low; }));
    EXPECT_EQ(other, low ? lower : upper);
    EXPECT_EQ(p.width * p.height, Rational(1));
  }
  EXPECT_EQ(across, (std::set<BlockId>{lower, upper}));
  for (std::uint32_t c : lb.corners) {
    EXPECT_NE(lb.nodes[c].node, t0);
    EXPECT_NE(lb.nodes[c].node, t1);
  }
  // Its two box edges along v at u = max are chains of 2 arcs; all others 1.
  std::size_t twoArcEdges = 0;
  for (const auto& list : lb.boxEdges) {
    EXPECT_TRUE(list.size() == 1 || list.size() == 2);
    twoArcEdges += list.size() == 2;
  }
  EXPECT_EQ(twoArcEdges, 2u);
  for (BlockId bl : {lower, upper}) {
    EXPECT_EQ(t.blocks[bl].nodes.size(), 8u);
    EXPECT_EQ(t.blocks[bl].arcs.size(), 12u);
    EXPECT_EQ(t.blocks[bl].patches.size(), 6u);
    bool hasT0 = false;
    for (std::uint32_t c : t.blocks[bl].corners) hasT0 = hasT0 || t.blocks[bl].nodes[c].node == t0;
    EXPECT_TRUE(hasT0);  // a corner of both right blocks
  }
  // The bottom patch of the left block [0,1]×[0,2]: one side is the chain of 2 arcs at x = 1.
  const auto bottomLeft = syn::planeFaces(mesh, 2, 0, [](const Vec3d& p) { return p[0] < 1; });
  const Patch& bl = t.patches[t.patchOfFace[bottomLeft.front()]];
  EXPECT_EQ(sorted(bl.faces), bottomLeft);
  std::vector<std::size_t> sideSizes;
  for (const auto& side : bl.sides) sideSizes.push_back(side.size());
  EXPECT_EQ(sorted(sideSizes), (std::vector<std::size_t>{1, 1, 1, 2}));
  for (const auto& side : bl.sides) {
    if (side.size() != 2) continue;
    for (const SideArc& sa : side)
      for (VertexId v : t.arcs[sa.arc].vertices) EXPECT_EQ(mesh.position(v)[0], 1.0);
  }
  // The T line: one arc between the T-nodes on three patches (two halves of u = 1, half plane).
  const Arc& line = t.arcs[t.arcOfEdge[syn::edgeAt(mesh, Vec3d(1, 1, 0), Vec3d(1, 1, 1))]];
  EXPECT_EQ(std::minmax(line.from, line.to), std::minmax(t0, t1));
  EXPECT_EQ(line.patches.size(), 3u);
}

TEST(TMeshBuild, LShapeWithAWallThroughItsConcaveEdge) {
  // Cells (0,0), (1,0), (0,1); wall u = 1 where it is interior (between cells (0,0) and (1,0)).
  SeamlessMap map = syn::cellUnion({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  syn::setWalls(map, syn::planeFaces(map.mesh, 0, 1, [](const Vec3d& p) { return p[1] < 1; }));
  const Built b = build(std::move(map));
  const TMesh& t = b.tm;
  const TetMesh& mesh = b.map.mesh;
  expectSound(b);
  // Nodes: 2 × 6 L corners + (1,0,z): 14. Arcs: 7 vertical + 2 × (7 outline pieces + wall line):
  // 23. Patches: bottom 2, top 2, y = 0 2, the other 5 sides 1 each, the wall: 12.
  EXPECT_EQ(countsOf(t), (Counts{14, 23, 12, 2}));
  const BlockId a = blockWhere(b, [](const Vec3d& p) { return p[0] < 1; });
  const BlockId c = blockWhere(b, [](const Vec3d& p) { return p[0] > 1; });
  ASSERT_NE(a, c);
  std::vector<Rational> ea, ec;
  for (std::size_t i = 0; i < 3; ++i) {
    ea.push_back(abs(Rational(t.blocks[a].boxMax[i] - t.blocks[a].boxMin[i])));
    ec.push_back(abs(Rational(t.blocks[c].boxMax[i] - t.blocks[c].boxMin[i])));
  }
  EXPECT_EQ(sorted(ea), (std::vector<Rational>{1, 1, 2}));
  EXPECT_EQ(sorted(ec), (std::vector<Rational>{1, 1, 1}));
  EXPECT_EQ(t.blocks[a].nodes.size(), 10u);
  EXPECT_EQ(t.blocks[a].arcs.size(), 15u);
  EXPECT_EQ(t.blocks[a].patches.size(), 7u);
  EXPECT_EQ(t.blocks[c].nodes.size(), 8u);
  EXPECT_EQ(t.blocks[c].arcs.size(), 12u);
  EXPECT_EQ(t.blocks[c].patches.size(), 6u);
  // The concave edge: an arc of index +1 on the boundary, between the T-nodes (1,1,z), on the
  // wall patch, the boundary patch x = 1 (y > 1) and the boundary patch y = 1 (x > 1).
  const EdgeId ce = syn::edgeAt(mesh, Vec3d(1, 1, 0), Vec3d(1, 1, 1));
  ASSERT_TRUE(t.arcOfEdge[ce].isValid());
  const Arc& concave = t.arcs[t.arcOfEdge[ce]];
  EXPECT_EQ(concave.singularIndex, 1);
  EXPECT_TRUE(concave.onBoundary);
  EXPECT_TRUE(concave.isFeature());
  EXPECT_EQ(concave.length, Rational(1));
  EXPECT_EQ(concave.patches.size(), 3u);
  const NodeId t0 = nodeAt(b, Vec3d(1, 1, 0)), t1 = nodeAt(b, Vec3d(1, 1, 1));
  EXPECT_EQ(std::minmax(concave.from, concave.to), std::minmax(t0, t1));
  for (NodeId n : t.nodes.ids()) {
    const bool tj = n == t0 || n == t1;
    EXPECT_EQ((t.nodes[n].flags & tm::kNodeTJunction) != 0, tj);
  }
  // The +1 node (concave corner) is a singular node too (three singular edges meet).
  EXPECT_NE(t.nodes[t0].flags & tm::kNodeSingular, 0);
}

// ---- singular prism
// ------------------------------------------------------------------------------

TEST(TMeshBuild, SingularPrismHasOneBlockPerSectorAndASingularCentralArc) {
  constexpr int a = 2, h = 2;
  for (int k : {3, 5}) {
    SCOPED_TRACE(testing::Message() << "k=" << k);
    flexhex::generate::PrismOptions o;
    o.valence = k;
    o.side = a;
    o.height = h;
    o.withWalls = true;
    const Built b = build(flexhex::generate::singularPrism(o));
    const TMesh& t = b.tm;
    const TetMesh& mesh = b.map.mesh;
    expectSound(b);
    // Nodes: 2 centre ends, 2k ray ends on the rim, 2k outer corners. Arcs: the centre, 2k cap
    // rays, k vertical ray ends, k vertical corners, 4k rim pieces. Patches: 4 boundary sides per
    // sector and k sector-side walls. Blocks: k sectors.
    EXPECT_EQ(countsOf(t),
              (Counts{static_cast<std::size_t>(2 + 4 * k), static_cast<std::size_t>(1 + 8 * k),
                      static_cast<std::size_t>(5 * k), static_cast<std::size_t>(k)}));

    // The central arc.
    std::vector<EdgeId> central;
    for (EdgeId e : mesh.edges()) {
      const auto& ev = mesh.edgeVertices(e);
      const TetId t0 = mesh.edgeFan(e).front();
      const Vec3Q& p = b.map.param(t0, ev[0]);
      const Vec3Q& q = b.map.param(t0, ev[1]);
      if (p[0] == 0 && p[1] == 0 && q[0] == 0 && q[1] == 0) central.push_back(e);
    }
    ASSERT_EQ(central.size(), static_cast<std::size_t>(h));
    const ArcId ca = t.arcOfEdge[central[0]];
    ASSERT_TRUE(ca.isValid());
    const Arc& arc = t.arcs[ca];
    EXPECT_EQ(sorted(arc.edges), central);
    EXPECT_EQ(arc.singularIndex, k - 4);
    EXPECT_EQ(arc.length, Rational(h));
    EXPECT_FALSE(arc.onBoundary);
    EXPECT_FALSE(arc.isFeature());
    EXPECT_EQ(arc.patches.size(), static_cast<std::size_t>(k));
    for (PatchId p : arc.patches) EXPECT_FALSE(t.patches[p].isBoundary());
    const NodeId bottom = t.nodeOfVertex[syn::vertexNear(mesh, Vec3d(0, 0, 0))];
    const NodeId top = t.nodeOfVertex[syn::vertexNear(mesh, Vec3d(0, 0, h))];
    EXPECT_EQ(std::minmax(arc.from, arc.to), std::minmax(bottom, top));
    EXPECT_EQ(t.nodes[bottom].flags, tm::kNodeSingular | tm::kNodeBoundary);
    EXPECT_EQ(t.nodes[bottom].arcs.size(), static_cast<std::size_t>(k + 1));

    // Singular indices of all arcs: −1 on the 5k right-angle arcs, 0 on the 3k ray arcs.
    std::map<int, std::size_t> byIndex;
    for (const Arc& x : t.arcs) ++byIndex[x.singularIndex];
    std::map<int, std::size_t> expected{{-1, 5u * static_cast<std::size_t>(k)},
                                        {0, 3u * static_cast<std::size_t>(k)}};
    ++expected[k - 4];
    EXPECT_EQ(byIndex, expected);
    for (const Node& n : t.nodes) {
      const Vec3d p = mesh.position(n.vertex);
      const double r = std::hypot(p[0], p[1]);
      if (std::abs(r - a * std::sqrt(2.0)) < 1e-9) {
        EXPECT_EQ(n.flags, tm::kNodeFeature | tm::kNodeSingular | tm::kNodeBoundary);
      } else if (std::abs(r - a) < 1e-9) {
        EXPECT_EQ(n.flags, tm::kNodeBoundary);  // ray end: flat, regular, no feature vertex
      } else {
        EXPECT_LT(r, 1e-9);
      }
    }

    // Blocks: one per sector, a box [0,a]²×[0,h] in its chart, 8 corner nodes including both
    // centre ends, 12 arcs, 6 patches.
    for (BlockId bl : t.blocks.ids()) {
      const Block& block = t.blocks[bl];
      EXPECT_EQ(block.tets.size(), static_cast<std::size_t>(6 * a * a * h));
      std::vector<Rational> ext;
      for (std::size_t i = 0; i < 3; ++i) ext.push_back(block.boxMax[i] - block.boxMin[i]);
      EXPECT_EQ(sorted(ext), (std::vector<Rational>{a, a, h}));
      EXPECT_EQ(block.nodes.size(), 8u);
      EXPECT_EQ(block.arcs.size(), 12u);
      EXPECT_EQ(block.patches.size(), 6u);
      std::set<NodeId> cornerNodes;
      for (std::uint32_t c : block.corners) cornerNodes.insert(block.nodes[c].node);
      EXPECT_EQ(cornerNodes.size(), 8u);
      EXPECT_EQ(cornerNodes.count(bottom) + cornerNodes.count(top), 2u);
      std::size_t centralOnBoxEdge = 0;
      for (const auto& list : block.boxEdges) {
        ASSERT_EQ(list.size(), 1u);
        centralOnBoxEdge += block.arcs[list[0]].arc == ca;
      }
      EXPECT_EQ(centralOnBoxEdge, 1u);
    }

    // Sector-side patches: the transition sector j−1 → sector j across ray j is Q:
    // (u, v, w) ↦ (v, −u, w) (shapes.hpp); the face lies at u = 0 in sector j−1 and at v = 0 in
    // sector j. In block charts the patch transition is Q conjugated by the tets' block charts:
    // a quarter turn about the central arc's direction.
    const Transition Q(syn::rotationOf({{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}}), Vec3Q(0, 0, 0));
    std::size_t interior = 0;
    for (const Patch& p : t.patches) {
      if (p.isBoundary()) continue;
      ++interior;
      ASSERT_NE(p.blocks[0], p.blocks[1]);
      EXPECT_EQ(p.faces.size(), static_cast<std::size_t>(2 * a * h));
      const FaceId f = p.faces.front();
      const auto& hf = mesh.faceHalfFaces(f);
      TetId prev = TetMesh::tetOf(hf[0]), next = TetMesh::tetOf(hf[1]);
      const VertexId v0 = mesh.faceVertices(f)[0];
      const VertexId v1 = mesh.faceVertices(f)[1];
      const VertexId v2 = mesh.faceVertices(f)[2];
      auto atU0 = [&](TetId tet) {
        return b.map.param(tet, v0)[0] == 0 && b.map.param(tet, v1)[0] == 0 &&
               b.map.param(tet, v2)[0] == 0;
      };
      if (!atU0(prev)) std::swap(prev, next);
      ASSERT_TRUE(atU0(prev));
      // Sanity: Q maps the face's corners from prev's chart to next's.
      for (VertexId v : mesh.faceVertices(f))
        EXPECT_EQ(Q.apply(b.map.param(prev, v)), b.map.param(next, v));
      const Transition prevToNext = t.tetToBlock[prev].inverse().then(Q).then(t.tetToBlock[next]);
      const bool prevIsHalf0 = t.blockOfTet[prev] == p.blocks[0];
      EXPECT_EQ(p.transition, prevIsHalf0 ? prevToNext : prevToNext.inverse());
      const Rotation r = p.transition.rotation();
      EXPECT_FALSE(r.isIdentity());
      EXPECT_FALSE(r.then(r).isIdentity());
      EXPECT_TRUE(r.then(r).then(r).then(r).isIdentity());
      // It fixes the centre's direction in the half-0 block chart.
      const Block& b0 = t.blocks[p.blocks[0]];
      for (const tm::BlockArc& ba : b0.arcs) {
        if (ba.arc != ca) continue;
        const auto q = r.quarterTurnsAbout(ba.direction);
        ASSERT_TRUE(q.has_value());
        EXPECT_TRUE(*q == 1 || *q == 3);
      }
    }
    EXPECT_EQ(interior, static_cast<std::size_t>(k));
  }
}

// ---- charts inside a block ------------------------------------------------------------------

TEST(TMeshBuild, ReChartedTetsInsideABlockAreAbsorbedIntoOneBlockChart) {
  // Box 2×2×2 with boundary walls only; three tets (including tet 0, which seeds the block) get
  // other charts. The block chart must still be one chart G of the original map: for every tet,
  // tetToBlock[t] ∘ (its chart) = G ∘ (original chart), and the box is G of the original box.
  const SeamlessMap original = wallBox(2, 2, 2, 1);
  SeamlessMap map = original;
  const std::vector<std::pair<TetId, Transition>> recharts{
      {TetId(0), syn::genericTransition()},
      {TetId(17), Transition(Rotation::aboutAxis(Direction(Axis::kU, false), 1),
                             Vec3Q(Rational(5), Rational(1, 4), Rational(0)))},
      {TetId(40), Transition(Rotation::identity(), Vec3Q(0, 0, 9))}};
  for (const auto& [t, T] : recharts) syn::transformTet(map, t, T);
  const Built b = build(std::move(map));
  expectSound(b);
  ASSERT_EQ(b.tm.blocks.size(), 1u);
  EXPECT_GT(b.analysis.transitions.numNonIdentity(), 0u);
  // G from tet 0: block position of its corner c is G(original param of c).
  const TetId t0(0);
  const Transition T0 = recharts[0].second;
  const Transition G = T0.then(b.tm.tetToBlock[t0]);
  for (TetId t : b.map.mesh.tets()) {
    for (std::size_t c = 0; c < 4; ++c) {
      EXPECT_EQ(b.tm.tetToBlock[t].apply(b.map.params[t][c]), G.apply(original.params[t][c]))
          << "tet " << t << " corner " << c;
    }
  }
  const auto [lo, hi] = bbox(boxCornersMapped(Vec3Q(0, 0, 0), Vec3Q(2, 2, 2), G));
  EXPECT_EQ(b.tm.blocks[BlockId(0)].boxMin, lo);
  EXPECT_EQ(b.tm.blocks[BlockId(0)].boxMax, hi);
  EXPECT_EQ(countsOf(b.tm), (Counts{8, 12, 6, 1}));
}

TEST(TMeshBuild, SingularPrismWithExplicitFeaturesBuildsTheSameComplex) {
  // The explicit features of generate::singularPrism are the ones the analysis derives anyway,
  // so the complex is unchanged and every feature arc carries a feature curve.
  constexpr int k = 5;
  flexhex::generate::PrismOptions o;
  o.valence = k;
  o.withWalls = true;
  o.withFeatures = true;
  const Built b = build(flexhex::generate::singularPrism(o));
  expectSound(b);
  EXPECT_EQ(countsOf(b.tm), (Counts{2 + 4 * k, 1 + 8 * k, 5 * k, k}));
  for (const Arc& arc : b.tm.arcs) EXPECT_EQ(arc.isFeature(), arc.singularIndex == -1);
  // Feature surfaces: 2 caps and k lateral sides, each split into patches along sector walls.
  std::set<flexhex::core::FeatureSurfaceId> surfaces;
  for (const Patch& p : b.tm.patches) {
    EXPECT_EQ(p.featureSurface.isValid(), p.isBoundary());
    if (p.featureSurface.isValid()) surfaces.insert(p.featureSurface);
  }
  EXPECT_EQ(surfaces.size(), static_cast<std::size_t>(2 + k));
}

// ---- a feature edge on a flat boundary face --------------------------------------------------

TEST(TMeshBuild, FeatureEdgeOnAFlatBoundaryFaceSplitsItsPatch) {
  // Box 2×1×1, boundary walls only, explicit feature edge (1,0,0)–(1,1,0) across the bottom.
  SeamlessMap map = wallBox(2, 1, 1, 1);
  const EdgeId fe = syn::edgeAt(map.mesh, Vec3d(1, 0, 0), Vec3d(1, 1, 0));
  ASSERT_TRUE(fe.isValid());
  map.features.edges = {fe};
  const Built b = build(std::move(map));
  const TMesh& t = b.tm;
  expectSound(b);
  // Nodes: 8 corners + both ends of the feature edge (feature vertices). Arcs: 12 box edges with
  // the two bottom x-edges split, + the feature edge: 15. Patches: 6 + 1 (bottom split): 7.
  EXPECT_EQ(countsOf(t), (Counts{10, 15, 7, 1}));
  const NodeId n0 = nodeAt(b, Vec3d(1, 0, 0)), n1 = nodeAt(b, Vec3d(1, 1, 0));
  ASSERT_TRUE(n0.isValid() && n1.isValid());
  for (NodeId n : {n0, n1})
    EXPECT_EQ(t.nodes[n].flags, tm::kNodeFeature | tm::kNodeBoundary | tm::kNodeTJunction);
  const Arc& arc = t.arcs[t.arcOfEdge[fe]];
  EXPECT_TRUE(arc.isFeature());
  EXPECT_EQ(arc.singularIndex, 0);
  EXPECT_EQ(arc.patches.size(), 2u);
  const Block& block = t.blocks[BlockId(0)];
  EXPECT_EQ(block.boxSides[static_cast<std::size_t>(Direction(Axis::kW, false).index())].size(),
            2u);
}

// ---- errors
// --------------------------------------------------------------------------------------

namespace {

/// Runs the build and returns the error it throws (fails the test if none).
std::optional<flexhex::core::Error> buildError(const SeamlessMap& map) {
  const MapAnalysis analysis = flexhex::analysis::analyzeMap(map);
  try {
    (void)tm::buildFromWalls(map, analysis);
  } catch (const flexhex::core::Error& e) {
    return e;
  }
  ADD_FAILURE() << "buildFromWalls did not throw";
  return std::nullopt;
}

}  // namespace

TEST(TMeshErrors, InteriorFeatureEdgeWithoutAWallIsRejected) {
  // Box 2×2×1 with boundary walls only; the interior vertical edge at x = y = 1 is a feature edge
  // but no wall plane passes through it.
  SeamlessMap map = wallBox(2, 2, 1, 1);
  const EdgeId fe = syn::edgeAt(map.mesh, Vec3d(1, 1, 0), Vec3d(1, 1, 1));
  ASSERT_TRUE(fe.isValid());
  ASSERT_FALSE(map.mesh.isBoundary(fe));
  map.features.edges = {fe};
  const auto err = buildError(map);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code(), ErrorCode::kInvalidInput);
  EXPECT_TRUE(contains(err->message(), "feature " + syn::edgeName(map.mesh, fe))) << err->message();
  EXPECT_TRUE(contains(err->message(), "wall")) << err->message();

  // With the wall planes through it the same map builds (4 blocks).
  SeamlessMap fixed = wallBox(2, 2, 1, 1, {1}, {1});
  fixed.features.edges = {fe};
  const Built b = build(std::move(fixed));
  expectSound(b);
  EXPECT_EQ(b.tm.blocks.size(), 4u);
  EXPECT_TRUE(b.tm.arcs[b.tm.arcOfEdge[fe]].isFeature());
}

TEST(TMeshErrors, MissingWallLeavesANonBoxBlock) {
  // The L shape with only its boundary as walls: one block of volume 3 in a 2×2×1 bounding box.
  SeamlessMap map = syn::cellUnion({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  syn::setWalls(map, {});
  const auto err = buildError(map);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code(), ErrorCode::kInvalidInput);
  EXPECT_TRUE(contains(err->message(), "not a parametric box")) << err->message();
}

TEST(TMeshErrors, SingularEdgeInsideABlockHasNoTransitionFreeChart) {
  // Prism k = 3 with only the boundary as walls: the single block winds around the singular
  // chain, so its transitions cannot be removed.
  flexhex::generate::PrismOptions o;
  o.valence = 3;
  SeamlessMap map = flexhex::generate::singularPrism(o);
  syn::setWalls(map, {});
  const auto err = buildError(map);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code(), ErrorCode::kUnsupported);
  EXPECT_TRUE(contains(err->message(), "transition-free")) << err->message();
}

TEST(TMeshErrors, FeatureVertexOffTheWallsIsRejected) {
  SeamlessMap map = wallBox(2, 2, 2, 1);
  const VertexId centre = syn::vertexAt(map.mesh, 1, 1, 1);
  ASSERT_FALSE(map.mesh.isBoundary(centre));
  map.features.vertices = {centre};
  const auto err = buildError(map);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code(), ErrorCode::kInvalidInput);
  EXPECT_TRUE(contains(err->message(), "feature vertex " + std::to_string(centre.index())))
      << err->message();
}

TEST(TMeshBuild, InteriorFeatureSurfaceOnAWallIsAPatchFeatureSurface) {
  // Box 2×1×1 with the plane x = 1 as a wall and its faces marked as features: the interior
  // patch carries the interior feature surface; the complex is the one of the plain split box.
  SeamlessMap map = wallBox(2, 1, 1, 1, {1});
  map.features.faces = syn::planeFaces(map.mesh, 0, 1);
  const Built b = build(std::move(map));
  expectSound(b);
  EXPECT_EQ(countsOf(b.tm), (Counts{12, 20, 11, 2}));
  const Patch& inner = b.tm.patches[b.tm.patchOfFace[b.map.features.faces.front()]];
  EXPECT_FALSE(inner.isBoundary());
  EXPECT_TRUE(inner.featureSurface.isValid());
  EXPECT_EQ(sorted(b.analysis.features.surfaces[inner.featureSurface].faces), sorted(inner.faces));
  // Every patch is on a feature surface now (boundary or the plane).
  for (const Patch& p : b.tm.patches) EXPECT_TRUE(p.featureSurface.isValid());
}

TEST(TMeshErrors, InteriorFeatureSurfaceWithoutAWallIsRejected) {
  SeamlessMap map = wallBox(2, 1, 1, 1);
  map.features.faces = syn::planeFaces(map.mesh, 0, 1);
  ASSERT_EQ(map.features.faces.size(), 2u);
  const MapAnalysis analysis = flexhex::analysis::analyzeMap(map);
  bool rejected = false;
  try {
    const TMesh t = tm::buildFromWalls(map, analysis);
    rejected = !tm::validate(map, analysis, t).ok();
  } catch (const flexhex::core::Error& e) {
    rejected = true;
    EXPECT_EQ(e.code(), ErrorCode::kInvalidInput) << e.what();
  }
  EXPECT_TRUE(rejected);
}

namespace {

/// Box 2×2×1 whose only interior wall is the half plane v = 1, u > 1: its border x = 1 ends
/// inside the volume at the edge (1,1,0)–(1,1,1).
SeamlessMap danglingSheetBox() {
  SeamlessMap map = wallBox(2, 2, 1, 1);
  syn::setWalls(map, syn::planeFaces(map.mesh, 1, 1, [](const Vec3d& p) { return p[0] > 1; }));
  return map;
}

}  // namespace

TEST(TMeshErrors, WallSheetEndingInsideTheVolumeIsRejected) {
  const SeamlessMap map = danglingSheetBox();
  const auto err = buildError(map);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code(), ErrorCode::kInvalidInput) << err->message();
}

TEST(TMeshErrors, WallSheetEndingInsideTheVolumeNamesTheFreeEdge) {
  const SeamlessMap map = danglingSheetBox();
  const EdgeId free = syn::edgeAt(map.mesh, Vec3d(1, 1, 0), Vec3d(1, 1, 1));
  ASSERT_TRUE(free.isValid());
  const auto err = buildError(map);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code(), ErrorCode::kInvalidInput);
  EXPECT_TRUE(contains(err->message(), syn::edgeName(map.mesh, free))) << err->message();
  EXPECT_TRUE(contains(err->message(), "ends inside the volume")) << err->message();
}

// ---- validation must be able to fail -----------------------------------------------------------

namespace {

struct Mutation {
  std::string name;
  std::function<void(TMesh&)> apply;
};

/// Number of problems validate() finds after one corruption of a copy of base's T-mesh.
std::size_t problemsAfter(const Built& base, const Mutation& m) {
  TMesh copy = base.tm;
  m.apply(copy);
  const tm::ValidationReport r = tm::validate(base.map, base.analysis, copy);
  EXPECT_EQ(r.ok(), r.count == 0);
  EXPECT_LE(r.problems.size(), r.count);
  if (r.count > 0) {
    try {
      tm::validateOrThrow(base.map, base.analysis, copy);
      ADD_FAILURE() << m.name << ": validateOrThrow did not throw";
    } catch (const flexhex::core::Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidStructure);
    }
  }
  return r.count;
}

PatchId firstInteriorPatch(const TMesh& t) {
  for (PatchId p : t.patches.ids())
    if (!t.patches[p].isBoundary()) return p;
  return PatchId::invalid();
}

PatchId firstBoundaryPatch(const TMesh& t) {
  for (PatchId p : t.patches.ids())
    if (t.patches[p].isBoundary()) return p;
  return PatchId::invalid();
}

ArcId firstArcWhere(const TMesh& t, const std::function<bool(const Arc&)>& pred) {
  for (ArcId a : t.arcs.ids())
    if (pred(t.arcs[a])) return a;
  return ArcId::invalid();
}

/// The T-junction complex: 3 blocks, interior patches, patch sides made of two arcs.
const Built& tjunctionBase() {
  static const Built b = build(halfPlaneBox());
  return b;
}

/// A single block 3×3×3: has vertices, edges and faces strictly inside (on no wall).
const Built& solidBase() {
  static const Built b = build(wallBox(3, 3, 3, 1));
  return b;
}

}  // namespace

TEST(TMeshValidate, BaseComplexesAreValid) {
  expectSound(tjunctionBase());
  expectSound(solidBase());
}

TEST(TMeshValidate, ReportsEveryCorruption) {
  const Built& base = tjunctionBase();
  const TMesh& t0 = base.tm;
  const PatchId inner = firstInteriorPatch(t0);
  const PatchId outer = firstBoundaryPatch(t0);
  ASSERT_TRUE(inner.isValid() && outer.isValid());
  const ArcId singular = firstArcWhere(t0, [](const Arc& a) { return a.singularIndex != 0; });
  const ArcId regular = firstArcWhere(t0, [](const Arc& a) { return a.singularIndex == 0; });
  const ArcId feature = firstArcWhere(t0, [](const Arc& a) { return a.isFeature(); });
  const ArcId longArc = firstArcWhere(t0, [](const Arc& a) { return a.edges.size() >= 2; });
  ASSERT_TRUE(singular.isValid() && regular.isValid() && feature.isValid() && longArc.isValid());
  // A patch side made of two arcs, and a patch whose sides 0 and 1 are single arcs.
  PatchId twoArcPatch = PatchId::invalid();
  std::size_t twoArcSide = 0;
  PatchId simplePatch = PatchId::invalid();
  for (PatchId p : t0.patches.ids()) {
    const Patch& patch = t0.patches[p];
    for (std::size_t s = 0; s < 4; ++s) {
      if (patch.sides[s].size() >= 2 && !twoArcPatch.isValid()) {
        twoArcPatch = p;
        twoArcSide = s;
      }
    }
    if (patch.sides[0].size() == 1 && patch.sides[1].size() == 1 && !simplePatch.isValid())
      simplePatch = p;
  }
  ASSERT_TRUE(twoArcPatch.isValid() && simplePatch.isValid());
  // A tet of block 0 and a different block.
  const TetId tet = t0.blocks[BlockId(0)].tets.front();
  const BlockId otherBlock(1);
  // A vertex that is no node, a singular tet edge.
  VertexId nonNode = VertexId::invalid();
  for (VertexId v : base.map.mesh.vertices())
    if (!t0.nodeOfVertex[v].isValid()) nonNode = v;
  ASSERT_TRUE(nonNode.isValid());
  const EdgeId singularEdge = t0.arcs[singular].edges.front();

  const std::vector<Mutation> mutations{
      {"arc length changed", [&](TMesh& t) { t.arcs[ArcId(0)].length += 1; }},
      {"arc length halved", [&](TMesh& t) { t.arcs[longArc].length /= 2; }},
      {"two arcs of a patch side swapped",
       [&](TMesh& t) {
         auto& side = t.patches[twoArcPatch].sides[twoArcSide];
         std::swap(side[0], side[1]);
       }},
      {"arcs of two patch sides swapped",
       [&](TMesh& t) {
         auto& p = t.patches[simplePatch];
         std::swap(p.sides[0][0], p.sides[1][0]);
       }},
      {"side arc orientation flipped",
       [&](TMesh& t) {
         auto& sa = t.patches[simplePatch].sides[0][0];
         sa.forward = !sa.forward;
       }},
      {"patch transition translated",
       [&](TMesh& t) {
         auto& p = t.patches[inner];
         p.transition = p.transition.then(Transition(Rotation::identity(), Vec3Q(1, 0, 0)));
       }},
      {"patch transition rotated",
       [&](TMesh& t) {
         auto& p = t.patches[inner];
         p.transition = p.transition.then(
             Transition(Rotation::aboutAxis(Direction(Axis::kW, true), 1), Vec3Q(0, 0, 0)));
       }},
      {"patch width changed", [&](TMesh& t) { t.patches[simplePatch].width += 1; }},
      {"patch halves swapped",
       [&](TMesh& t) {
         auto& p = t.patches[inner];
         std::swap(p.blocks[0], p.blocks[1]);
         std::swap(p.blockPatch[0], p.blockPatch[1]);
       }},
      {"block box max moved", [&](TMesh& t) { t.blocks[BlockId(0)].boxMax[0] += 1; }},
      {"block box min moved", [&](TMesh& t) { t.blocks[BlockId(0)].boxMin[2] -= Rational(1, 2); }},
      {"tet dropped from a block", [&](TMesh& t) { t.blocks[BlockId(0)].tets.pop_back(); }},
      {"tet mapped to another block", [&](TMesh& t) { t.blockOfTet[tet] = otherBlock; }},
      {"tet chart shifted",
       [&](TMesh& t) {
         t.tetToBlock[tet] =
             t.tetToBlock[tet].then(Transition(Rotation::identity(), Vec3Q(0, 0, 1)));
       }},
      {"singular arc relabelled regular", [&](TMesh& t) { t.arcs[singular].singularIndex = 0; }},
      {"regular arc relabelled singular", [&](TMesh& t) { t.arcs[regular].singularIndex = 1; }},
      {"feature arc loses its curve",
       [&](TMesh& t) { t.arcs[feature].featureCurve = flexhex::core::FeatureCurveId::invalid(); }},
      {"singular edge detached from its arc",
       [&](TMesh& t) { t.arcOfEdge[singularEdge] = ArcId::invalid(); }},
      {"arc shortened by one edge",
       [&](TMesh& t) {
         t.arcs[longArc].edges.pop_back();
         t.arcs[longArc].vertices.pop_back();
       }},
      {"node moved to another vertex", [&](TMesh& t) { t.nodes[NodeId(0)].vertex = nonNode; }},
      {"block corners swapped",
       [&](TMesh& t) {
         auto& c = t.blocks[BlockId(0)].corners;
         std::swap(c[0], c[7]);
       }},
      {"block arc direction reversed",
       [&](TMesh& t) {
         auto& ba = t.blocks[BlockId(0)].arcs[0];
         ba.direction = ba.direction.opposite();
       }},
      {"block node position moved",
       [&](TMesh& t) { t.blocks[BlockId(0)].nodes[0].position[0] += 1; }},
      {"box edge emptied", [&](TMesh& t) { t.blocks[BlockId(0)].boxEdges[0].clear(); }},
      {"patch dropped from a box side",
       [&](TMesh& t) {
         for (auto& side : t.blocks[BlockId(0)].boxSides) {
           if (!side.empty()) {
             side.pop_back();
             return;
           }
         }
       }},
  };
  for (const Mutation& m : mutations) {
    SCOPED_TRACE(m.name);
    EXPECT_GT(problemsAfter(base, m), 0u) << m.name << " was not detected";
  }
}

// Corruptions of the embedding maps and of per-block incidences that the documented invariants
// (validate.hpp: "the embedding maps ... agree both ways", "each block's incidences are
// consistent") cover.

TEST(TMeshValidate, ReportsAFaceMissingFromItsPatch) {
  const Built& base = solidBase();
  const Mutation m{"face dropped from its patch (patchOfFace still names the patch)",
                   [](TMesh& t) { t.patches[PatchId(0)].faces.pop_back(); }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsAStrayNodeOfVertex) {
  const Built& base = solidBase();
  const VertexId inside = syn::vertexAt(base.map.mesh, 1, 1, 1);
  ASSERT_FALSE(base.map.mesh.isBoundary(inside));
  const Mutation m{"inner vertex mapped to node 0",
                   [&](TMesh& t) { t.nodeOfVertex[inside] = NodeId(0); }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsAStrayArcOfEdge) {
  const Built& base = solidBase();
  const EdgeId inside = syn::edgeAt(base.map.mesh, Vec3d(1, 1, 1), Vec3d(2, 1, 1));
  ASSERT_FALSE(base.map.mesh.isBoundary(inside));
  const Mutation m{"inner edge mapped to arc 0", [&](TMesh& t) { t.arcOfEdge[inside] = ArcId(0); }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsAStrayPatchOfFace) {
  const Built& base = solidBase();
  const auto inner = syn::planeFaces(base.map.mesh, 0, 1);
  ASSERT_FALSE(inner.empty());
  const FaceId f = inner.front();
  const Mutation m{"inner face mapped to patch 0",
                   [&](TMesh& t) { t.patchOfFace[f] = PatchId(0); }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsANonIdentityBoundaryPatchTransition) {
  const Built& base = solidBase();
  const Mutation m{"boundary patch transition shifted", [](TMesh& t) {
                     t.patches[PatchId(0)].transition =
                         Transition(Rotation::identity(), Vec3Q(1, 0, 0));
                   }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsSwappedBoxEdgeArcLists) {
  const Built& base = solidBase();
  const Mutation m{"box edges 0 and 1 swapped", [](TMesh& t) {
                     auto& e = t.blocks[BlockId(0)].boxEdges;
                     std::swap(e[0], e[1]);
                   }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsAPatchOnTheWrongBoxSide) {
  const Built& base = solidBase();
  const Mutation m{"block patch side flipped", [](TMesh& t) {
                     auto& bp = t.blocks[BlockId(0)].patches[0];
                     bp.side = bp.side.opposite();
                   }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsACorruptHalfOneFrame) {
  const Built& base = tjunctionBase();
  const PatchId p = firstInteriorPatch(base.tm);
  ASSERT_TRUE(p.isValid());
  const Mutation m{"half-1 frame direction reversed", [&](TMesh& t) {
                     const Patch& patch = t.patches[p];
                     auto& bp1 = t.blocks[patch.blocks[1]].patches[patch.blockPatch[1]];
                     bp1.dirS = bp1.dirS.opposite();
                   }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsWrongArcPatchLists) {
  const Built& base = solidBase();
  const Mutation m{"arc patch list changed", [](TMesh& t) {
                     auto& ps = t.arcs[ArcId(0)].patches;
                     ps.pop_back();
                   }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}
