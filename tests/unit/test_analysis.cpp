// Map analysis: transitions and singularities on small synthetic maps (expectations derived
// in analysis_test_support.hpp from the geometry of each input).
#include "analysis_test_support.hpp"

using namespace analysis_test;

// ---- transitions ------------------------------------------------------------------------------

TEST(AnalysisTransitions, IdentityBoxHasOnlyIdentityTransitions) {
  const SeamlessMap map = makeBox(3, 2, 2);
  const FaceTransitions t = computeTransitions(map);
  EXPECT_EQ(t.numNonIdentity(), 0u);
  EXPECT_EQ(t.maxResidual(), 0.0);
  EXPECT_TRUE(t.isExact());
  EXPECT_TRUE(t.inexactFaces().empty());
  for (TetId tet : map.mesh.tets())
    for (int f = 0; f < 4; ++f)
      EXPECT_TRUE(t.across(TetMesh::halfFace(tet, f)).isIdentity()) << "tet " << tet << " f " << f;
}

TEST(AnalysisTransitions, OneReChartedTetCarriesTheTransitionOnItsInteriorFaces) {
  const SeamlessMap box = makeBox(2, 2, 2);
  // A generic rotation + translation, a pure quarter turn, a pure translation.
  const std::vector<Transition> charts{
      syn::genericTransition(),
      Transition(Rotation::aboutAxis(Direction(Axis::kW, true), 1), Vec3Q(0, 0, 0)),
      Transition(Rotation::identity(), Vec3Q(Rational(1, 3), Rational(0), Rational(-2)))};
  // Tet 0 lies in the corner cell; the last tet in the opposite corner cell; both touch the
  // boundary and the centre.
  for (const TetId t :
       {TetId(0), TetId(static_cast<std::uint32_t>(box.mesh.numTets() - 1)), TetId(20)}) {
    for (const Transition& T : charts) {
      SCOPED_TRACE(testing::Message() << "tet " << t << " chart " << T);
      SeamlessMap map = box;
      syn::transformTet(map, t, T);
      ASSERT_GT(flexhex::mesh::parametricVolume6(map, t), 0);
      const FaceTransitions tr = computeTransitions(map);
      const std::vector<int> interior = syn::interiorLocalFaces(map.mesh, t);
      ASSERT_FALSE(interior.empty());
      EXPECT_EQ(tr.numNonIdentity(), interior.size());
      EXPECT_TRUE(tr.isExact());
      std::set<HalfFaceId> expectedNonIdentity;
      for (int f : interior) {
        const HalfFaceId h = TetMesh::halfFace(t, f);
        const HalfFaceId o = map.mesh.opposite(h);
        // chart(t) = T(old chart) and the neighbour keeps the old chart: t → neighbour is T⁻¹.
        EXPECT_EQ(tr.across(h), T.inverse());
        EXPECT_EQ(tr.across(o), T);
        expectedNonIdentity.insert(h);
        expectedNonIdentity.insert(o);
      }
      for (TetId u : map.mesh.tets()) {
        for (int f = 0; f < 4; ++f) {
          const HalfFaceId h = TetMesh::halfFace(u, f);
          if (expectedNonIdentity.count(h) == 0) {
            EXPECT_TRUE(tr.across(h).isIdentity());
          }
        }
      }

      // Singularities and features do not depend on the choice of charts.
      const std::array<double, 3> n{2, 2, 2};
      const Singularities s = computeSingularities(map, tr);
      expectBoxSingularities(map, s, n);
      const Features feat = computeFeatures(map, tr, s);
      expectBoxFeatures(map, feat, n, 0);
    }
  }
}

// A translation whose three odd denominators (3^500, 5^340, 7^280: ~790 bits each, pairwise
// coprime) have a common denominator of ~2 370 bits, past the 32 words of mesh::PackedCommon:
// the transitions are found on GMP integers instead, exactly as on words.
TEST(AnalysisTransitions, TranslationPastTheWordCapacityIsFoundOnGmpIntegers) {
  const SeamlessMap box = makeBox(2, 2, 2);
  mpz_class d3, d5, d7;
  mpz_ui_pow_ui(d3.get_mpz_t(), 3, 500);
  mpz_ui_pow_ui(d5.get_mpz_t(), 5, 340);
  mpz_ui_pow_ui(d7.get_mpz_t(), 7, 280);
  const Transition T(Rotation::aboutAxis(Direction(Axis::kV, false), 1),
                     Vec3Q(Rational(1, d3), Rational(-2, d5), Rational(5, d7)));
  SeamlessMap map = box;
  const TetId t(20);
  syn::transformTet(map, t, T);
  const FaceTransitions tr = computeTransitions(map);
  const std::vector<int> interior = syn::interiorLocalFaces(map.mesh, t);
  ASSERT_FALSE(interior.empty());
  EXPECT_TRUE(tr.isExact());
  EXPECT_EQ(tr.numNonIdentity(), interior.size());
  for (int f : interior) {
    const HalfFaceId h = TetMesh::halfFace(t, f);
    EXPECT_EQ(tr.across(h), T.inverse());
    EXPECT_EQ(tr.across(map.mesh.opposite(h)), T);
  }
}

TEST(AnalysisTransitions, NonSeamlessFaceIsReportedByName) {
  const SeamlessMap box = makeBox(2, 2, 2);
  const VertexId centre = syn::vertexAt(box.mesh, 1, 1, 1);
  ASSERT_TRUE(centre.isValid());
  ASSERT_FALSE(box.mesh.isBoundary(centre));
  const TetId t = box.mesh.vertexTets(centre).front();
  const int corner = box.mesh.localCorner(t, centre);
  const Rational delta(1, 64);  // exact in double, so the double residual is exactly delta
  SeamlessMap map = box;
  map.params.set(t, corner, 0, map.params.value(t, corner, 0) + delta);
  flexhex::mesh::refreshDoubleParams(map);
  ASSERT_GT(flexhex::mesh::parametricVolume6(map, t), 0);

  // The broken faces: t's faces through the centre (all interior); the other face of t keeps
  // its three unperturbed corners.
  std::vector<FaceId> broken;
  for (int f = 0; f < 4; ++f)
    if (f != corner) broken.push_back(map.mesh.tetFace(t, f));
  std::sort(broken.begin(), broken.end());
  for (FaceId f : broken) ASSERT_FALSE(map.mesh.isBoundary(f));
  ASSERT_EQ(broken.size(), 3u);

  try {
    (void)computeTransitions(map);
    ADD_FAILURE() << "no error for a non-seamless map";
  } catch (const flexhex::core::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNotSeamless);
    for (FaceId f : broken)
      EXPECT_TRUE(contains(e.message(), syn::faceName(map.mesh, f))) << e.message();
    EXPECT_TRUE(contains(e.message(), "3 interior faces")) << e.message();
  }
  // analyzeMap propagates it.
  EXPECT_THROW((void)an::analyzeMap(map), flexhex::core::Error);

  // Only maxReported faces are listed.
  TransitionOptions few;
  few.maxReported = 1;
  try {
    (void)computeTransitions(map, few);
    ADD_FAILURE() << "no error";
  } catch (const flexhex::core::Error& e) {
    std::size_t listed = 0;
    for (FaceId f : broken) listed += contains(e.message(), syn::faceName(map.mesh, f));
    EXPECT_EQ(listed, 1u) << e.message();
    EXPECT_TRUE(contains(e.message(), "...")) << e.message();
  }

  // A tolerance below the perturbation still rejects the map.
  TransitionOptions tight;
  tight.tolerance = flexhex::core::toDouble(delta) / 2;
  try {
    (void)computeTransitions(map, tight);
    ADD_FAILURE() << "no error below the tolerance";
  } catch (const flexhex::core::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNotSeamless);
    EXPECT_TRUE(contains(e.message(), "tolerance")) << e.message();
  }

  // A tolerance above it accepts the map and reports the perturbation as the residual.
  TransitionOptions loose;
  loose.tolerance = flexhex::core::toDouble(delta) * 2;
  const FaceTransitions tr = computeTransitions(map, loose);
  EXPECT_FALSE(tr.isExact());
  EXPECT_EQ(tr.maxResidual(), flexhex::core::toDouble(delta));
  std::vector<FaceId> inexact;
  for (const an::SeamProblem& p : tr.inexactFaces()) {
    inexact.push_back(p.face);
    EXPECT_EQ(p.residual, flexhex::core::toDouble(delta));
  }
  EXPECT_EQ(sorted(inexact), broken);
  // The accepted faces get the nearest rotation, the identity.
  for (FaceId f : broken) EXPECT_TRUE(tr.rotationAcross(map.mesh.faceHalfFaces(f)[0]).isIdentity());
}

// ---- singularities -----------------------------------------------------------------------------

TEST(AnalysisSingularities, IdentityBoxHasTheTwelveBoxEdgesAsBoundaryCurves) {
  for (const auto& n : std::vector<std::array<int, 3>>{{1, 1, 1}, {3, 2, 2}}) {
    SCOPED_TRACE(testing::Message() << n[0] << "x" << n[1] << "x" << n[2]);
    const SeamlessMap map = makeBox(n[0], n[1], n[2]);
    const FaceTransitions tr = computeTransitions(map);
    const Singularities s = computeSingularities(map, tr);
    expectBoxSingularities(map, s, {double(n[0]), double(n[1]), double(n[2])});
    // The same facts on a box built here cell by cell (not by generate::box).
    std::vector<syn::GridPoint> cells;
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y)
        for (int x = 0; x < n[0]; ++x) cells.push_back({x, y, z});
    const SeamlessMap own = syn::cellUnion(cells);
    const FaceTransitions ownTr = computeTransitions(own);
    EXPECT_EQ(ownTr.numNonIdentity(), 0u);
    const Singularities ownS = computeSingularities(own, ownTr);
    expectBoxSingularities(own, ownS, {double(n[0]), double(n[1]), double(n[2])});
    expectBoxFeatures(own, computeFeatures(own, ownTr, ownS),
                      {double(n[0]), double(n[1]), double(n[2])}, 0);
    // Per-tet dihedral angles: a box-edge edge has one 90° tet, regular edges sum to 2 or 4.
    for (EdgeId e : s.edges) {
      double sum = 0;
      for (TetId t : map.mesh.edgeFan(e)) sum += an::dihedralQuarterTurns(map, t, e);
      EXPECT_NEAR(sum, 1.0, 1e-9);
      // The direction is the box edge's axis.
      const auto d = an::edgeDirection(map, e, map.mesh.edgeFan(e).front());
      ASSERT_TRUE(d.has_value());
      EXPECT_EQ(static_cast<int>(d->axis()), objectAxis(map.mesh, e));
      EXPECT_TRUE(d->isPositive());  // edgeVertices are ascending ids = ascending coordinate
    }
  }
}

TEST(AnalysisSingularities, PrismCentralChainIsOneInteriorCurveOfIndexKMinus4) {
  constexpr int a = 2, h = 3;
  for (int k : {3, 5}) {
    SCOPED_TRACE(testing::Message() << "k=" << k);
    const SeamlessMap map = makePrism(k, a, h);
    const FaceTransitions tr = computeTransitions(map);
    // Only the k sector sides (a·h unit squares, 2 triangles each) carry a transition.
    EXPECT_EQ(tr.numNonIdentity(), static_cast<std::size_t>(2 * k * a * h));
    const Singularities s = computeSingularities(map, tr);
    EXPECT_TRUE(s.unaligned.empty());
    EXPECT_TRUE(s.holonomyMismatch.empty());

    const std::vector<EdgeId> central = prismCentralEdges(map);
    ASSERT_EQ(central.size(), static_cast<std::size_t>(h));
    const std::vector<EdgeId> rightAngle = prismRightAngleEdges(map, a, h);
    // k vertical corners of h edges, 2k rim sides of a edges on each cap.
    ASSERT_EQ(rightAngle.size(), static_cast<std::size_t>(k * h + 4 * k * a));
    EXPECT_EQ(s.edges, sorted(unionOf(central, rightAngle)));
    for (EdgeId e : central) {
      EXPECT_FALSE(map.mesh.isBoundary(e));
      EXPECT_EQ(s.index[e], k - 4);
      EXPECT_NEAR(s.angleQuarterTurns[e], k, 1e-9);
      // Holonomy: a rotation about the edge by ±k quarter turns that fixes the edge.
      const TetId t0 = map.mesh.edgeFan(e).front();
      const auto d = an::edgeDirection(map, e, t0);
      ASSERT_TRUE(d.has_value());
      EXPECT_EQ(d->axis(), Axis::kW);
      const Transition hol = an::edgeHolonomy(map, tr, e);
      const auto q = hol.rotation().quarterTurnsAbout(*d);
      ASSERT_TRUE(q.has_value()) << hol;
      EXPECT_TRUE(*q == k % 4 || *q == (4 - k % 4) % 4) << hol;
      const auto& ev = map.mesh.edgeVertices(e);
      EXPECT_EQ(hol.apply(map.param(t0, ev[0])), map.param(t0, ev[0]));
      EXPECT_EQ(hol.apply(map.param(t0, ev[1])), map.param(t0, ev[1]));
    }
    for (EdgeId e : rightAngle) {
      EXPECT_EQ(s.index[e], -1);
      EXPECT_NEAR(s.angleQuarterTurns[e], 1.0, 1e-9);
    }
    // Every other interior edge has trivial holonomy.
    for (EdgeId e : map.mesh.edges()) {
      if (map.mesh.isBoundary(e) || std::binary_search(central.begin(), central.end(), e)) continue;
      EXPECT_TRUE(an::edgeHolonomy(map, tr, e).rotation().isIdentity()) << "edge " << e;
    }

    // Nodes: both ends of the central chain (one singular edge each; the rays on the caps are
    // flat: 90° in each of two sectors) and the 2k outer corners (three right-angle edges).
    const VertexId bottom = syn::vertexNear(map.mesh, Vec3d(0, 0, 0));
    const VertexId top = syn::vertexNear(map.mesh, Vec3d(0, 0, h));
    ASSERT_TRUE(bottom.isValid() && top.isValid());
    const std::vector<VertexId> corners = prismOuterCorners(map, a, h);
    ASSERT_EQ(corners.size(), static_cast<std::size_t>(2 * k));
    EXPECT_EQ(s.nodes, unionOf(corners, {bottom, top}));

    // Curves: the central one, k vertical corners, and 2k rims (each rim of a cap runs from a
    // corner through a ray end, where it is straight across the sector side, to the next corner).
    ASSERT_EQ(s.curves.size(), static_cast<std::size_t>(1 + 3 * k));
    std::size_t interiorCurves = 0, verticals = 0, rims = 0;
    for (const an::SingularCurve& c : s.curves) {
      expectChain(map.mesh, c);
      EXPECT_FALSE(c.closed);
      if (!c.boundary) {
        ++interiorCurves;
        EXPECT_EQ(c.index, k - 4);
        EXPECT_EQ(sorted(c.edges), central);
        EXPECT_EQ(std::minmax(c.vertices.front(), c.vertices.back()), std::minmax(bottom, top));
        continue;
      }
      EXPECT_EQ(c.index, -1);
      if (c.edges.size() == static_cast<std::size_t>(h)) ++verticals;
      if (c.edges.size() == static_cast<std::size_t>(2 * a)) ++rims;
      EXPECT_TRUE(std::binary_search(corners.begin(), corners.end(), c.vertices.front()));
      EXPECT_TRUE(std::binary_search(corners.begin(), corners.end(), c.vertices.back()));
    }
    EXPECT_EQ(interiorCurves, 1u);
    EXPECT_EQ(verticals, static_cast<std::size_t>(k));
    EXPECT_EQ(rims, static_cast<std::size_t>(2 * k));
  }
}

TEST(AnalysisSingularities, LShapeHasAConcaveBoundaryEdgeOfIndexPlusOne) {
  // Cells (0,0), (1,0), (0,1) of a 2×2 grid, two layers: the edge x = y = 1 is concave (270°).
  std::vector<syn::GridPoint> cells;
  for (int z = 0; z < 2; ++z)
    for (const auto& [x, y] : std::vector<std::pair<int, int>>{{0, 0}, {1, 0}, {0, 1}})
      cells.push_back({x, y, z});
  const SeamlessMap map = syn::cellUnion(cells);
  for (TetId t : map.mesh.tets()) ASSERT_GT(flexhex::mesh::parametricVolume6(map, t), 0);
  const MapAnalysis a = analyze(map);
  const Singularities& s = a.singularities;
  EXPECT_EQ(a.transitions.numNonIdentity(), 0u);

  const std::vector<EdgeId> concave = syn::edgesWhere(map.mesh, [](const Vec3d& p, const Vec3d& q) {
    return p[0] == 1 && p[1] == 1 && q[0] == 1 && q[1] == 1;
  });
  ASSERT_EQ(concave.size(), 2u);
  // Convex vertical corners of the L and the 2 × 8 unit edges of its top and bottom outlines.
  const std::vector<std::pair<double, double>> convexXY{{0, 0}, {2, 0}, {2, 1}, {1, 2}, {0, 2}};
  const std::vector<EdgeId> convexVertical =
      syn::edgesWhere(map.mesh, [&](const Vec3d& p, const Vec3d& q) {
        for (const auto& [x, y] : convexXY)
          if (p[0] == x && p[1] == y && q[0] == x && q[1] == y) return true;
        return false;
      });
  ASSERT_EQ(convexVertical.size(), 10u);
  auto onOutline = [](const Vec3d& p) {
    const double x = p[0], y = p[1];
    return y == 0 || x == 0 || (x == 2 && y <= 1) || (y == 1 && x >= 1) || (x == 1 && y >= 1) ||
           (y == 2 && x <= 1);
  };
  const std::vector<EdgeId> outline =
      syn::edgesWhere(map.mesh, [&](const Vec3d& p, const Vec3d& q) {
        if (p[2] != q[2] || (p[2] != 0 && p[2] != 2)) return false;
        // Both ends on the outline and the edge axis-parallel along it (not a cap diagonal).
        const bool axisParallel = p[0] == q[0] || p[1] == q[1];
        const Vec3d mid = (p + q) * 0.5;
        return axisParallel && onOutline(p) && onOutline(q) && onOutline(mid);
      });
  ASSERT_EQ(outline.size(), 16u);

  for (EdgeId e : concave) {
    EXPECT_TRUE(map.mesh.isBoundary(e));
    EXPECT_EQ(s.index[e], 1);
    EXPECT_NEAR(s.angleQuarterTurns[e], 3.0, 1e-9);
  }
  for (EdgeId e : unionOf(convexVertical, outline)) {
    EXPECT_EQ(s.index[e], -1) << "edge " << e;
    EXPECT_NEAR(s.angleQuarterTurns[e], 1.0, 1e-9);
  }
  EXPECT_EQ(s.edges, unionOf(unionOf(concave, convexVertical), outline));

  // The concave chain is one boundary curve of index +1 between the two concave corners.
  ASSERT_TRUE(s.curveOfEdge[concave[0]].isValid());
  const an::SingularCurve& c = s.curves[s.curveOfEdge[concave[0]]];
  EXPECT_EQ(sorted(c.edges), concave);
  EXPECT_EQ(c.index, 1);
  EXPECT_TRUE(c.boundary);
  EXPECT_EQ(std::minmax(c.vertices.front(), c.vertices.back()),
            std::minmax(syn::vertexAt(map.mesh, 1, 1, 0), syn::vertexAt(map.mesh, 1, 1, 2)));
  // 6 vertical chains + 2 × 6 outline sides; nodes at the 2 × 6 corners of the L.
  EXPECT_EQ(s.curves.size(), 18u);
  EXPECT_EQ(s.nodes.size(), 12u);
  // All of them are feature curves (sharp, creases); the L has 8 flat sides.
  EXPECT_EQ(a.features.edges, s.edges);
  EXPECT_EQ(a.features.curves.size(), 18u);
  EXPECT_EQ(a.features.surfaces.size(), 8u);
}
