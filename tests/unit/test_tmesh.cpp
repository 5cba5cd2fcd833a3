// T-mesh construction from walls (tmesh::buildFromWalls) and its validation (tmesh::validate) on
// small synthetic maps. Expected counts are derived from the wall layout of each input:
// - nodes: box corners, and every point where a wall sheet's border meets another arc;
// - arcs: box edges and wall-sheet borders, split at nodes;
// - patches: the boundary sides and interior sheets, split wherever another sheet meets them;
// - blocks: the cells cut out by the walls.
// For every (contractible) input the complex must also satisfy V − E + F − C = 1.

#include "tmesh_test_support.hpp"

using namespace tmesh_test;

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
