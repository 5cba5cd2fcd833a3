// T-mesh construction on the singular prism and on inputs with explicit features.
#include "tmesh_test_support.hpp"

using namespace tmesh_test;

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
      EXPECT_EQ(b.tm.tetToBlock.apply(t, b.map.params[t][c]), G.apply(original.params[t][c]))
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
