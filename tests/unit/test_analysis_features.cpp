// Map analysis: features, alignment and the summary on small synthetic maps.
#include "analysis_test_support.hpp"

using namespace analysis_test;

// ---- features --------------------------------------------------------------------------------

TEST(AnalysisFeatures, IdentityBoxFeaturesAreBoundaryBoxEdgesAndCorners) {
  const std::array<double, 3> n{3, 2, 2};
  const SeamlessMap map = makeBox(3, 2, 2);
  const MapAnalysis a = analyze(map);
  expectBoxFeatures(map, a.features, n, 0);
}

TEST(AnalysisFeatures, ExplicitBoxFeaturesOnlyAddTheExplicitFlag) {
  // generate::box marks exactly what the analysis derives anyway: corners, box edges, boundary.
  const std::array<double, 3> n{3, 2, 2};
  const SeamlessMap map = makeBox(3, 2, 2, /*withFeatures=*/true);
  const MapAnalysis a = analyze(map);
  expectBoxFeatures(map, a.features, n, an::kFeatureExplicit);
}

TEST(AnalysisFeatures, SlitChainInsideABoxFaceIsOneCurveWithTwoFeatureVertexEnds) {
  const std::array<double, 3> n{4, 3, 1};
  SeamlessMap map = makeBox(4, 3, 1);
  const Vec3d p1(1, 1, 0), p2(2, 1, 0), p3(3, 1, 0);
  const std::vector<EdgeId> chain{syn::edgeAt(map.mesh, p1, p2), syn::edgeAt(map.mesh, p2, p3)};
  ASSERT_TRUE(chain[0].isValid() && chain[1].isValid());
  map.features.edges = sorted(chain);
  const Features f = analyze(map).features;

  const std::vector<EdgeId> boxEdges = boxEdgeEdges(map.mesh, n);
  EXPECT_EQ(f.edges, unionOf(boxEdges, chain));
  // On the flat bottom: two feature faces of one normal axis, so only the explicit flag.
  for (EdgeId e : chain) EXPECT_EQ(f.edgeFlags[e], an::kFeatureExplicit);
  // Ends have one feature edge: implied feature vertices; the middle has two.
  const VertexId v1 = syn::vertexAt(map.mesh, p1), v2 = syn::vertexAt(map.mesh, p2),
                 v3 = syn::vertexAt(map.mesh, p3);
  EXPECT_EQ(f.vertices, unionOf(boxCorners(map.mesh, n), {v1, v3}));
  EXPECT_EQ(f.vertexFlags[v1], an::kFeatureImplied);
  EXPECT_EQ(f.vertexFlags[v3], an::kFeatureImplied);
  EXPECT_EQ(f.vertexFlags[v2], 0);
  EXPECT_EQ(f.isCurveBreak[v2], 0);
  // 12 box-edge curves and the slit.
  ASSERT_EQ(f.curves.size(), 13u);
  ASSERT_TRUE(f.curveOfEdge[chain[0]].isValid());
  EXPECT_EQ(f.curveOfEdge[chain[0]], f.curveOfEdge[chain[1]]);
  const an::FeatureCurve& c = f.curves[f.curveOfEdge[chain[0]]];
  expectChain(map.mesh, c);
  EXPECT_EQ(c.edges.size(), 2u);
  EXPECT_EQ(c.vertices[1], v2);
  EXPECT_EQ(std::minmax(c.vertices.front(), c.vertices.back()), std::minmax(v1, v3));
  // A slit does not disconnect the bottom: still 6 surfaces.
  EXPECT_EQ(f.surfaces.size(), 6u);
  EXPECT_EQ(f.surfaces[f.surfaceOfFace[syn::planeFaces(map.mesh, 2, 0).front()]].faces.size(), 24u);
}

TEST(AnalysisFeatures, ChainAcrossABoxFaceSplitsItsSurfaceAndTheBoxEdges) {
  const std::array<double, 3> n{4, 3, 1};
  SeamlessMap map = makeBox(4, 3, 1);
  std::vector<EdgeId> chain;
  for (int x = 0; x < 4; ++x)
    chain.push_back(syn::edgeAt(map.mesh, Vec3d(x, 1, 0), Vec3d(x + 1, 1, 0)));
  for (EdgeId e : chain) ASSERT_TRUE(e.isValid());
  map.features.edges = sorted(chain);
  const Features f = analyze(map).features;

  EXPECT_EQ(f.edges, unionOf(boxEdgeEdges(map.mesh, n), chain));
  // The ends lie on the bottom y-edges of the box: 2 + 1 feature edges there.
  const VertexId a = syn::vertexAt(map.mesh, 0, 1, 0), b = syn::vertexAt(map.mesh, 4, 1, 0);
  EXPECT_EQ(f.vertices, unionOf(boxCorners(map.mesh, n), {a, b}));
  // The two bottom y-edges split at the ends: 14 box-edge curves and the chain.
  EXPECT_EQ(f.curves.size(), 15u);
  const an::FeatureCurve& c = f.curves[f.curveOfEdge[chain[0]]];
  EXPECT_EQ(sorted(c.edges), sorted(chain));
  EXPECT_EQ(std::minmax(c.vertices.front(), c.vertices.back()), std::minmax(a, b));
  // The bottom falls into y < 1 (4 unit squares) and y > 1 (8): 7 surfaces.
  EXPECT_EQ(f.surfaces.size(), 7u);
  const auto below = syn::planeFaces(map.mesh, 2, 0, [](const Vec3d& p) { return p[1] < 1; });
  const auto above = syn::planeFaces(map.mesh, 2, 0, [](const Vec3d& p) { return p[1] > 1; });
  ASSERT_EQ(below.size(), 8u);
  ASSERT_EQ(above.size(), 16u);
  EXPECT_EQ(sorted(f.surfaces[f.surfaceOfFace[below.front()]].faces), below);
  EXPECT_EQ(sorted(f.surfaces[f.surfaceOfFace[above.front()]].faces), above);
}

TEST(AnalysisFeatures, ChainTurningAParametricCornerBreaksThereWithoutAFeatureVertex) {
  const std::array<double, 3> n{4, 3, 1};
  SeamlessMap map = makeBox(4, 3, 1);
  const Vec3d p1(1, 1, 0), p2(2, 1, 0), p3(2, 2, 0);
  const std::vector<EdgeId> chain{syn::edgeAt(map.mesh, p1, p2), syn::edgeAt(map.mesh, p2, p3)};
  ASSERT_TRUE(chain[0].isValid() && chain[1].isValid());
  map.features.edges = sorted(chain);
  const Features f = analyze(map).features;
  const VertexId turn = syn::vertexAt(map.mesh, p2);
  EXPECT_EQ(f.vertexFlags[turn], 0);   // two feature edges
  EXPECT_EQ(f.isCurveBreak[turn], 1);  // but the axis changes from u to v
  EXPECT_TRUE(std::binary_search(f.curveBreaks.begin(), f.curveBreaks.end(), turn));
  EXPECT_EQ(f.vertices, unionOf(boxCorners(map.mesh, n),
                                {syn::vertexAt(map.mesh, p1), syn::vertexAt(map.mesh, p3)}));
  EXPECT_EQ(f.curves.size(), 14u);
  EXPECT_NE(f.curveOfEdge[chain[0]], f.curveOfEdge[chain[1]]);
  for (EdgeId e : chain) EXPECT_EQ(f.curves[f.curveOfEdge[e]].edges.size(), 1u);
}

TEST(AnalysisFeatures, InteriorFeaturePlaneImpliesItsBorderAndSplitsTheBoundary) {
  // Box 2×2×2 with the 8 faces of the plane x = 1 marked.
  const std::array<double, 3> n{2, 2, 2};
  SeamlessMap map = makeBox(2, 2, 2);
  const std::vector<FaceId> plane = syn::planeFaces(map.mesh, 0, 1);
  ASSERT_EQ(plane.size(), 8u);
  map.features.faces = plane;
  const Features f = analyze(map).features;

  std::vector<FaceId> faces = syn::boundaryFaces(map.mesh);
  faces.insert(faces.end(), plane.begin(), plane.end());
  EXPECT_EQ(f.faces, sorted(faces));
  for (FaceId face : plane) EXPECT_EQ(f.faceFlags[face], an::kFeatureExplicit);

  // The square's border: 8 boundary edges with 3 feature faces (2 boundary + 1 plane): implied.
  const std::vector<EdgeId> border = syn::edgesWhere(map.mesh, [](const Vec3d& p, const Vec3d& q) {
    if (p[0] != 1 || q[0] != 1) return false;
    const bool yFixed = p[1] == q[1] && (p[1] == 0 || p[1] == 2);
    const bool zFixed = p[2] == q[2] && (p[2] == 0 || p[2] == 2);
    return yFixed || zFixed;
  });
  ASSERT_EQ(border.size(), 8u);
  for (EdgeId e : border) EXPECT_EQ(f.edgeFlags[e], an::kFeatureImplied) << "edge " << e;
  // Edges inside the square have the two plane faces of one normal axis: not features.
  for (EdgeId e : syn::edgesWhere(
           map.mesh, [](const Vec3d&p, const Vec3d&q) { return p[0] == 1 && q[0] == 1; })) {
    if (!std::binary_search(border.begin(), border.end(), e)) {
      EXPECT_EQ(f.edgeFlags[e], 0);
    }
  }
  EXPECT_EQ(f.edges, unionOf(boxEdgeEdges(map.mesh, n), border));

  // Square corners sit on box edges: 2 box-edge + 2 border edges = 4; border midpoints have 2.
  const std::vector<VertexId> squareCorners = syn::verticesWhere(map.mesh, [](const Vec3d& p) {
    return p[0] == 1 && (p[1] == 0 || p[1] == 2) && (p[2] == 0 || p[2] == 2);
  });
  ASSERT_EQ(squareCorners.size(), 4u);
  EXPECT_EQ(f.vertices, unionOf(boxCorners(map.mesh, n), squareCorners));
  EXPECT_EQ(f.vertexFlags[syn::vertexAt(map.mesh, 1, 1, 0)], 0);
  EXPECT_EQ(f.vertexFlags[syn::vertexAt(map.mesh, 1, 1, 1)], 0);

  // Curves: 4 x-edges split in two (1 edge each), 8 y/z-edges (2 edges), 4 border sides (2).
  ASSERT_EQ(f.curves.size(), 20u);
  std::size_t ones = 0, twos = 0;
  for (const an::FeatureCurve& c : f.curves) {
    expectChain(map.mesh, c);
    ones += c.edges.size() == 1;
    twos += c.edges.size() == 2;
  }
  EXPECT_EQ(ones, 8u);
  EXPECT_EQ(twos, 12u);

  // Surfaces: x = 0, x = 2 whole; the 4 other sides cut in two by the border; the plane itself.
  ASSERT_EQ(f.surfaces.size(), 11u);
  const an::FeatureSurface& inner = f.surfaces[f.surfaceOfFace[plane.front()]];
  EXPECT_EQ(sorted(inner.faces), plane);
  for (int axis : {1, 2}) {
    for (double side : {0.0, 2.0}) {
      const auto left =
          syn::planeFaces(map.mesh, axis, side, [](const Vec3d& p) { return p[0] < 1; });
      const auto right =
          syn::planeFaces(map.mesh, axis, side, [](const Vec3d& p) { return p[0] > 1; });
      ASSERT_EQ(left.size(), 4u);
      EXPECT_EQ(sorted(f.surfaces[f.surfaceOfFace[left.front()]].faces), left);
      EXPECT_EQ(sorted(f.surfaces[f.surfaceOfFace[right.front()]].faces), right);
      EXPECT_NE(f.surfaceOfFace[left.front()], f.surfaceOfFace[right.front()]);
    }
  }
}

TEST(AnalysisFeatures, PrismFeaturesFollowTheCornersAcrossSectorSides) {
  constexpr int a = 2, h = 1;
  for (int k : {3, 5}) {
    SCOPED_TRACE(testing::Message() << "k=" << k);
    const SeamlessMap map = makePrism(k, a, h);
    const MapAnalysis an = analyze(map);
    const Features& f = an.features;
    const std::vector<EdgeId> rightAngle = prismRightAngleEdges(map, a, h);
    // The interior central chain is singular but not a feature.
    EXPECT_EQ(f.edges, rightAngle);
    // Creases: the two boundary faces at a 90° edge have normals on different axes. At a ray end
    // on the outside the two faces (u = a in one sector, v = a in the next) are coplanar once
    // mapped into one chart, so that edge is neither sharp nor a crease.
    for (EdgeId e : rightAngle) EXPECT_EQ(f.edgeFlags[e], an::kFeatureSharp | an::kFeatureCrease);
    const std::vector<VertexId> corners = prismOuterCorners(map, a, h);
    EXPECT_EQ(f.vertices, corners);
    EXPECT_EQ(f.curveBreaks, corners);
    // The feature curves are the boundary singular curves (no axis change at the ray ends).
    std::set<std::vector<EdgeId>> featureCurves, boundaryCurves;
    for (const an::FeatureCurve& c : f.curves) featureCurves.insert(sorted(c.edges));
    for (const an::SingularCurve& c : an.singularities.curves)
      if (c.boundary) boundaryCurves.insert(sorted(c.edges));
    EXPECT_EQ(f.curves.size(), static_cast<std::size_t>(3 * k));
    EXPECT_EQ(featureCurves, boundaryCurves);
    // Surfaces: both caps (k·a² squares each) and k lateral sides (each the u = a side of one
    // sector and the v = a side of its neighbour: 2·a·h squares).
    ASSERT_EQ(f.surfaces.size(), static_cast<std::size_t>(2 + k));
    std::size_t caps = 0, laterals = 0, total = 0;
    for (const an::FeatureSurface& s : f.surfaces) {
      total += s.faces.size();
      bool allBottom = true, allTop = true;
      for (FaceId face : s.faces) {
        for (VertexId v : map.mesh.faceVertices(face)) {
          allBottom = allBottom && map.mesh.position(v)[2] == 0.0;
          allTop = allTop && map.mesh.position(v)[2] == h;
        }
      }
      if (allBottom || allTop) {
        ++caps;
        EXPECT_EQ(s.faces.size(), static_cast<std::size_t>(2 * k * a * a));
      } else {
        ++laterals;
        EXPECT_EQ(s.faces.size(), static_cast<std::size_t>(2 * 2 * a * h));
      }
    }
    EXPECT_EQ(caps, 2u);
    EXPECT_EQ(laterals, static_cast<std::size_t>(k));
    EXPECT_EQ(total, syn::boundaryFaces(map.mesh).size());
  }
}

TEST(AnalysisFeatures, FeatureChainThroughASingularVertexBreaksThere) {
  // Prism k = 5, height 2: mark the rays 0 and 2 on the level w = 1 (object angles 0 and 4π/5).
  // They meet at the centre (0, 0, 1), which touches the non-feature interior singular chain.
  constexpr int k = 5, a = 2, h = 2;
  SeamlessMap map = makePrism(k, a, h);
  auto rayVertex = [&](int ray, double r) {
    const double phi = 2 * kPi * ray / k;
    return syn::vertexNear(map.mesh, Vec3d(r * std::cos(phi), r * std::sin(phi), 1));
  };
  const VertexId centre = rayVertex(0, 0);
  std::vector<EdgeId> ray0{map.mesh.findEdge(centre, rayVertex(0, 1)),
                           map.mesh.findEdge(rayVertex(0, 1), rayVertex(0, 2))};
  std::vector<EdgeId> ray2{map.mesh.findEdge(centre, rayVertex(2, 1)),
                           map.mesh.findEdge(rayVertex(2, 1), rayVertex(2, 2))};
  for (EdgeId e : unionOf(ray0, ray2)) ASSERT_TRUE(e.isValid());
  map.features.edges = unionOf(ray0, ray2);
  const MapAnalysis an = analyze(map);
  const Features& f = an.features;

  const std::vector<EdgeId> rightAngle = prismRightAngleEdges(map, a, h);
  EXPECT_EQ(f.edges, unionOf(rightAngle, map.features.edges));
  // Interior edges without feature faces: explicit only.
  for (EdgeId e : map.features.edges) EXPECT_EQ(f.edgeFlags[e], an::kFeatureExplicit);
  EXPECT_EQ(f.vertexFlags[centre], 0);  // two feature edges
  EXPECT_EQ(f.isCurveBreak[centre], 1);
  EXPECT_EQ(f.vertices, unionOf(prismOuterCorners(map, a, h), {rayVertex(0, 2), rayVertex(2, 2)}));
  EXPECT_EQ(f.curves.size(), static_cast<std::size_t>(3 * k + 2));
  ASSERT_NE(f.curveOfEdge[ray0[0]], f.curveOfEdge[ray2[0]]);
  EXPECT_EQ(sorted(f.curves[f.curveOfEdge[ray0[0]]].edges), sorted(ray0));
  EXPECT_EQ(sorted(f.curves[f.curveOfEdge[ray2[0]]].edges), sorted(ray2));
}

// ---- alignment and the whole analysis -----------------------------------------------------------

TEST(AnalysisAlignment, DiagonalFeatureEdgeIsUnalignedAndRejected) {
  SeamlessMap map = makeBox(1, 1, 1);
  // The bottom square is cut by its min-max diagonal.
  const EdgeId diagonal = syn::edgeAt(map.mesh, Vec3d(0, 0, 0), Vec3d(1, 1, 0));
  ASSERT_TRUE(diagonal.isValid());
  EXPECT_FALSE(an::edgeDirection(map, diagonal, map.mesh.edgeFan(diagonal).front()).has_value());
  map.features.edges = {diagonal};
  try {
    (void)analyze(map);
    ADD_FAILURE() << "no error for an unaligned feature edge";
  } catch (const flexhex::core::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNotAligned);
    EXPECT_TRUE(contains(e.message(), "feature " + syn::edgeName(map.mesh, diagonal)))
        << e.message();
  }
  const MapAnalysis a = analyze(map, /*requireAligned=*/false);
  EXPECT_EQ(a.features.unalignedEdges, std::vector<EdgeId>{diagonal});
  EXPECT_TRUE(a.features.unalignedFaces.empty());
  const std::vector<std::string> problems = an::alignmentProblems(map, a);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(contains(problems[0], syn::edgeName(map.mesh, diagonal)));
}

TEST(AnalysisAlignment, SlantedFeatureFaceIsUnaligned) {
  SeamlessMap map = makeBox(1, 1, 1);
  const FaceId slanted =
      map.mesh.findFace(syn::vertexAt(map.mesh, 0, 0, 0), syn::vertexAt(map.mesh, 1, 0, 0),
                        syn::vertexAt(map.mesh, 1, 1, 1));
  ASSERT_TRUE(slanted.isValid());
  ASSERT_FALSE(map.mesh.isBoundary(slanted));
  const TetId t = TetMesh::tetOf(map.mesh.faceHalfFaces(slanted)[0]);
  EXPECT_FALSE(an::faceNormalAxis(map, slanted, t).has_value());
  // An axis-planar face for comparison: a bottom face has normal w.
  const FaceId bottom = syn::planeFaces(map.mesh, 2, 0).front();
  EXPECT_EQ(an::faceNormalAxis(map, bottom, TetMesh::tetOf(map.mesh.faceHalfFaces(bottom)[0])),
            Axis::kW);
  map.features.faces = {slanted};
  EXPECT_THROW((void)analyze(map), flexhex::core::Error);
  const MapAnalysis a = analyze(map, false);
  EXPECT_EQ(a.features.unalignedFaces, std::vector<FaceId>{slanted});
  // The face's border edges have one feature face: implied features (and two are diagonals).
  for (int i = 0; i < 3; ++i) {
    const auto& fv = map.mesh.faceVertices(slanted);
    const EdgeId e = map.mesh.findEdge(fv[static_cast<std::size_t>(i)],
                                       fv[static_cast<std::size_t>((i + 1) % 3)]);
    EXPECT_NE(a.features.edgeFlags[e] & an::kFeatureImplied, 0);
  }
}

TEST(AnalysisSummary, BoxFiguresFollowFromItsShape) {
  flexhex::generate::BoxOptions o;
  o.nx = 3;
  o.ny = 2;
  o.nz = 1;
  o.withWalls = true;
  o.wallPlanesU = {1, 2};
  const SeamlessMap map = flexhex::generate::box(o);
  const MapAnalysis a = analyze(map);
  const an::MapSummary s = an::summarize(map, a);
  EXPECT_EQ(s.vertices, 4u * 3u * 2u);
  EXPECT_EQ(s.tets, 36u);
  EXPECT_EQ(s.boundaryFaces, 4u * (6 + 2 + 3));
  EXPECT_EQ(s.meshComponents, 1u);
  EXPECT_EQ(s.boundaryEuler, std::vector<long>{2});
  EXPECT_EQ(s.paramVolume, Rational(6));
  EXPECT_EQ(s.blocksFromWalls, 3u);
  EXPECT_EQ(s.nonIdentityTransitions, 0u);
  EXPECT_EQ(s.singularInterior.size(), 0u);
  EXPECT_EQ(s.singularBoundary, (std::map<int, std::size_t>{{-1, 4u * (3 + 2 + 1)}}));
  EXPECT_EQ(s.singularCurves, 12u);
  EXPECT_EQ(s.singularNodes, 8u);
  EXPECT_EQ(s.featureCurves, 12u);
  EXPECT_EQ(s.featureSurfaces, 6u);
  EXPECT_EQ(s.featureVertices, 8u);
}

TEST(AnalysisFeatures, CreasesAreJudgedInACommonChart) {
  // Box 2×2×2. Explicit interior faces: the plane x = 1 restricted to y < 1, and the plane
  // y = 1 restricted to x < 1. They meet along the interior line x = y = 1 (2 edges), where the
  // two feature faces have normals u and v: a crease. Inside the flat square x = 1, y < 1 the two
  // feature faces at an edge are coplanar: no crease. Both must hold however the tets are charted,
  // so the test is repeated with every tet at x > 1 or y > 1 re-charted by a generic transition.
  for (bool recharted : {false, true}) {
    SCOPED_TRACE(testing::Message() << "recharted=" << recharted);
    SeamlessMap map = makeBox(2, 2, 2);
    const auto xPlane = syn::planeFaces(map.mesh, 0, 1, [](const Vec3d& p) { return p[1] < 1; });
    const auto yPlane = syn::planeFaces(map.mesh, 1, 1, [](const Vec3d& p) { return p[0] < 1; });
    ASSERT_EQ(xPlane.size(), 4u);
    ASSERT_EQ(yPlane.size(), 4u);
    std::vector<FaceId> marked = xPlane;
    marked.insert(marked.end(), yPlane.begin(), yPlane.end());
    map.features.faces = sorted(marked);
    if (recharted) {
      for (TetId t : map.mesh.tets()) {
        Vec3d c(0, 0, 0);
        for (VertexId v : map.mesh.tetVertices(t)) c += map.mesh.position(v) * 0.25;
        if (c[0] > 1 || c[1] > 1) syn::transformTet(map, t, syn::genericTransition());
      }
      ASSERT_GT(computeTransitions(map).numNonIdentity(), 0u);
    }
    const Features f = analyze(map).features;
    const std::vector<EdgeId> line = syn::edgesWhere(map.mesh, [](const Vec3d& p, const Vec3d& q) {
      return p[0] == 1 && p[1] == 1 && q[0] == 1 && q[1] == 1;
    });
    ASSERT_EQ(line.size(), 2u);
    for (EdgeId e : line) {
      EXPECT_FALSE(map.mesh.isBoundary(e));
      EXPECT_EQ(f.edgeFlags[e], an::kFeatureCrease) << "edge " << e;
    }
    // The diagonal inside the square x = 1, 0 ≤ y ≤ 1, 0 ≤ z ≤ 1 and the edge (1,0.5..): the
    // interior edges of the square with two coplanar feature faces.
    const std::vector<EdgeId> flatInside =
        syn::edgesWhere(map.mesh, [](const Vec3d& p, const Vec3d& q) {
          if (p[0] != 1 || q[0] != 1) return false;
          const Vec3d m = (p + q) * 0.5;
          return m[1] > 0 && m[1] < 1 && m[2] > 0 && m[2] < 2;
        });
    ASSERT_FALSE(flatInside.empty());
    for (EdgeId e : flatInside) EXPECT_EQ(f.edgeFlags[e], 0) << "edge " << e;
    // The crease line's ends lie on the boundary (z = 0 and z = 2): the line is one feature
    // curve, and the L-shaped interior surface is cut into its two flat halves.
    EXPECT_EQ(f.curveOfEdge[line[0]], f.curveOfEdge[line[1]]);
    EXPECT_EQ(sorted(f.surfaces[f.surfaceOfFace[xPlane.front()]].faces), xPlane);
    EXPECT_EQ(sorted(f.surfaces[f.surfaceOfFace[yPlane.front()]].faces), yPlane);
  }
}
