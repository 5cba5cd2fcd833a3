// Map analysis (transitions, singularities, features) on small synthetic maps whose expected
// transitions, singular edges and features are derived here from the geometry of the input:
// - a box is convex with 12 right-angled edges: their tet edges are the only singular edges
//   (boundary, 90°, index −1), they form 12 curves between 8 corner nodes;
// - a prism of k quadrant sectors has a central chain of angle k·90° (index k − 4);
// - an L shape adds one concave (270°, index +1) boundary edge;
// - explicit feature marks are expanded by the definitions in analysis/features.hpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/analysis/map_summary.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/generate/shapes.hpp"
#include "synthetic_maps.hpp"

namespace {

using flexhex::analysis::AnalysisOptions;
using flexhex::analysis::computeFeatures;
using flexhex::analysis::computeSingularities;
using flexhex::analysis::computeTransitions;
using flexhex::analysis::FaceTransitions;
using flexhex::analysis::Features;
using flexhex::analysis::MapAnalysis;
using flexhex::analysis::Singularities;
using flexhex::analysis::TransitionOptions;
using flexhex::core::Axis;
using flexhex::core::Direction;
using flexhex::core::EdgeId;
using flexhex::core::ErrorCode;
using flexhex::core::FaceId;
using flexhex::core::HalfFaceId;
using flexhex::core::Rational;
using flexhex::core::Rotation;
using flexhex::core::TetId;
using flexhex::core::Transition;
using flexhex::core::Vec3d;
using flexhex::core::Vec3Q;
using flexhex::core::VertexId;
using flexhex::mesh::SeamlessMap;
using flexhex::mesh::TetMesh;
namespace syn = flexhex::synthetic;
namespace an = flexhex::analysis;

constexpr double kPi = std::numbers::pi;

SeamlessMap makeBox(int nx, int ny, int nz, bool withFeatures = false) {
  flexhex::generate::BoxOptions o;
  o.nx = nx;
  o.ny = ny;
  o.nz = nz;
  o.withFeatures = withFeatures;
  return flexhex::generate::box(o);
}

MapAnalysis analyze(const SeamlessMap& map, bool requireAligned = true) {
  AnalysisOptions o;
  o.requireAligned = requireAligned;
  return an::analyzeMap(map, o);
}

bool isExtreme(double x, double n) {
  return x == 0.0 || x == n;
}

/// Tet edges lying on one of the 12 edges of the box [0,nx]×[0,ny]×[0,nz]: both ends share two
/// coordinates that are at the box's extremes.
std::vector<EdgeId> boxEdgeEdges(const TetMesh& mesh, const std::array<double, 3>& n) {
  return syn::edgesWhere(mesh, [&](const Vec3d& a, const Vec3d& b) {
    int fixed = 0;
    for (std::size_t i = 0; i < 3; ++i) fixed += a[i] == b[i] && isExtreme(a[i], n[i]);
    return fixed >= 2;
  });
}

std::vector<VertexId> boxCorners(const TetMesh& mesh, const std::array<double, 3>& n) {
  return syn::verticesWhere(mesh, [&](const Vec3d& p) {
    return isExtreme(p[0], n[0]) && isExtreme(p[1], n[1]) && isExtreme(p[2], n[2]);
  });
}

/// The single axis along which an edge runs in object space (grid maps), or −1.
int objectAxis(const TetMesh& mesh, EdgeId e) {
  const auto& ev = mesh.edgeVertices(e);
  const Vec3d d = mesh.position(ev[1]) - mesh.position(ev[0]);
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (d[static_cast<std::size_t>(i)] == 0.0) continue;
    if (axis >= 0) return -1;
    axis = i;
  }
  return axis;
}

/// The chain structure of a curve: edges.size() + 1 vertices, consecutive vertices joined by the
/// listed edge.
template <class Curve>
void expectChain(const TetMesh& mesh, const Curve& c) {
  ASSERT_EQ(c.vertices.size(), c.edges.size() + 1);
  for (std::size_t i = 0; i < c.edges.size(); ++i)
    EXPECT_EQ(mesh.findEdge(c.vertices[i], c.vertices[i + 1]), c.edges[i]) << "link " << i;
}

template <class T>
std::vector<T> sorted(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return v;
}

std::vector<EdgeId> unionOf(std::vector<EdgeId> a, const std::vector<EdgeId>& b) {
  a.insert(a.end(), b.begin(), b.end());
  syn::sortUnique(a);
  return a;
}

std::vector<VertexId> unionOf(std::vector<VertexId> a, const std::vector<VertexId>& b) {
  a.insert(a.end(), b.begin(), b.end());
  syn::sortUnique(a);
  return a;
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

/// Expected facts of the feature-free analysis of the box [0,nx]×[0,ny]×[0,nz].
void expectBoxSingularities(const SeamlessMap& map, const Singularities& s,
                            const std::array<double, 3>& n) {
  const TetMesh& mesh = map.mesh;
  const std::vector<EdgeId> expected = boxEdgeEdges(mesh, n);
  ASSERT_EQ(expected.size(), static_cast<std::size_t>(4 * (n[0] + n[1] + n[2])));
  EXPECT_EQ(s.edges, expected);
  for (EdgeId e : mesh.edges()) {
    const bool onBoxEdge = std::binary_search(expected.begin(), expected.end(), e);
    if (onBoxEdge) {
      EXPECT_TRUE(mesh.isBoundary(e));
      EXPECT_EQ(s.index[e], -1) << "edge " << e;
      EXPECT_NEAR(s.angleQuarterTurns[e], 1.0, 1e-9) << "edge " << e;
      EXPECT_TRUE(s.isSingular(e));
    } else {
      EXPECT_EQ(s.index[e], 0) << "edge " << e;
      EXPECT_NEAR(s.angleQuarterTurns[e], mesh.isBoundary(e) ? 2.0 : 4.0, 1e-9) << "edge " << e;
    }
  }
  EXPECT_TRUE(s.unaligned.empty());
  EXPECT_TRUE(s.holonomyMismatch.empty());

  const std::vector<VertexId> corners = boxCorners(mesh, n);
  ASSERT_EQ(corners.size(), 8u);
  EXPECT_EQ(s.nodes, corners);
  for (VertexId v : mesh.vertices())
    EXPECT_EQ(s.isNode[v] != 0, std::binary_search(corners.begin(), corners.end(), v));

  // 12 curves, one per box edge: a chain of n_axis collinear tet edges from corner to corner.
  ASSERT_EQ(s.curves.size(), 12u);
  std::array<int, 3> perAxis{0, 0, 0};
  std::set<std::pair<VertexId, VertexId>> ends;
  for (flexhex::core::SingularCurveId c : s.curves.ids()) {
    const an::SingularCurve& curve = s.curves[c];
    SCOPED_TRACE(testing::Message() << "curve " << c);
    expectChain(mesh, curve);
    EXPECT_EQ(curve.index, -1);
    EXPECT_TRUE(curve.boundary);
    EXPECT_FALSE(curve.closed);
    const int axis = objectAxis(mesh, curve.edges.front());
    ASSERT_GE(axis, 0);
    ++perAxis[static_cast<std::size_t>(axis)];
    EXPECT_EQ(curve.edges.size(), static_cast<std::size_t>(n[static_cast<std::size_t>(axis)]));
    for (EdgeId e : curve.edges) {
      EXPECT_EQ(objectAxis(mesh, e), axis);
      EXPECT_EQ(s.curveOfEdge[e], c);
    }
    EXPECT_TRUE(std::binary_search(corners.begin(), corners.end(), curve.vertices.front()));
    EXPECT_TRUE(std::binary_search(corners.begin(), corners.end(), curve.vertices.back()));
    ends.insert(std::minmax(curve.vertices.front(), curve.vertices.back()));
  }
  EXPECT_EQ(perAxis, (std::array<int, 3>{4, 4, 4}));
  EXPECT_EQ(ends.size(), 12u);  // 12 distinct corner pairs: the 12 box edges
  for (EdgeId e : mesh.edges())
    EXPECT_EQ(s.curveOfEdge[e].isValid(), s.isSingular(e)) << "edge " << e;
}

/// The box's features without explicit marks: boundary faces, the box-edge edges (sharp and
/// creases: their two boundary faces have normals on different axes), the 8 corners (three
/// feature edges), 12 curves and the 6 sides.
void expectBoxFeatures(const SeamlessMap& map, const Features& f, const std::array<double, 3>& n,
                       std::uint8_t extraFlags) {
  const TetMesh& mesh = map.mesh;
  EXPECT_EQ(f.faces, syn::boundaryFaces(mesh));
  for (FaceId face : mesh.faces())
    EXPECT_EQ(f.faceFlags[face], mesh.isBoundary(face) ? an::kFeatureBoundary | extraFlags : 0)
        << "face " << face;
  const std::vector<EdgeId> edges = boxEdgeEdges(mesh, n);
  EXPECT_EQ(f.edges, edges);
  for (EdgeId e : mesh.edges()) {
    const bool on = std::binary_search(edges.begin(), edges.end(), e);
    EXPECT_EQ(f.edgeFlags[e], on ? an::kFeatureSharp | an::kFeatureCrease | extraFlags : 0)
        << "edge " << e;
  }
  const std::vector<VertexId> corners = boxCorners(mesh, n);
  EXPECT_EQ(f.vertices, corners);
  for (VertexId v : corners) EXPECT_EQ(f.vertexFlags[v], an::kFeatureImplied | extraFlags);
  EXPECT_EQ(f.curveBreaks, corners);
  ASSERT_EQ(f.curves.size(), 12u);
  for (flexhex::core::FeatureCurveId c : f.curves.ids()) {
    const an::FeatureCurve& curve = f.curves[c];
    expectChain(mesh, curve);
    EXPECT_FALSE(curve.closed);
    const int axis = objectAxis(mesh, curve.edges.front());
    ASSERT_GE(axis, 0);
    EXPECT_EQ(curve.edges.size(), static_cast<std::size_t>(n[static_cast<std::size_t>(axis)]));
    for (EdgeId e : curve.edges) EXPECT_EQ(f.curveOfEdge[e], c);
    EXPECT_TRUE(std::binary_search(corners.begin(), corners.end(), curve.vertices.front()));
    EXPECT_TRUE(std::binary_search(corners.begin(), corners.end(), curve.vertices.back()));
  }
  // Six sides: each surface is all faces of one box side, 2 triangles per unit square.
  ASSERT_EQ(f.surfaces.size(), 6u);
  std::set<std::pair<int, double>> sides;
  for (const an::FeatureSurface& s : f.surfaces) {
    const auto& v0 = mesh.faceVertices(s.faces.front());
    int axis = -1;
    for (int i = 0; i < 3; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const double x = mesh.position(v0[0])[ui];
      if (isExtreme(x, n[ui]) && mesh.position(v0[1])[ui] == x && mesh.position(v0[2])[ui] == x)
        axis = i;
    }
    ASSERT_GE(axis, 0);
    const auto ua = static_cast<std::size_t>(axis);
    const double plane = mesh.position(v0[0])[ua];
    sides.insert({axis, plane});
    const std::vector<FaceId> expected = syn::planeFaces(mesh, axis, plane);
    EXPECT_EQ(sorted(s.faces), expected);
    EXPECT_EQ(s.faces.size(), static_cast<std::size_t>(2 * n[(ua + 1) % 3] * n[(ua + 2) % 3]));
  }
  EXPECT_EQ(sides.size(), 6u);
  EXPECT_TRUE(f.unalignedEdges.empty());
  EXPECT_TRUE(f.unalignedFaces.empty());
}

}  // namespace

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

TEST(AnalysisTransitions, NonSeamlessFaceIsReportedByName) {
  const SeamlessMap box = makeBox(2, 2, 2);
  const VertexId centre = syn::vertexAt(box.mesh, 1, 1, 1);
  ASSERT_TRUE(centre.isValid());
  ASSERT_FALSE(box.mesh.isBoundary(centre));
  const TetId t = box.mesh.vertexTets(centre).front();
  const int corner = box.mesh.localCorner(t, centre);
  const Rational delta(1, 64);  // exact in double, so the double residual is exactly delta
  SeamlessMap map = box;
  map.params[t][static_cast<std::size_t>(corner)][0] += delta;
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

namespace {

SeamlessMap makePrism(int k, int side, int height, bool withFeatures = false) {
  flexhex::generate::PrismOptions o;
  o.valence = k;
  o.side = side;
  o.height = height;
  o.withFeatures = withFeatures;
  return flexhex::generate::singularPrism(o);
}

/// Edges on the central axis: u = v = 0 at both ends in the chart of a tet containing them
/// (in every sector chart the axis is u = v = 0).
std::vector<EdgeId> prismCentralEdges(const SeamlessMap& map) {
  std::vector<EdgeId> out;
  for (EdgeId e : map.mesh.edges()) {
    const auto& ev = map.mesh.edgeVertices(e);
    const TetId t = map.mesh.edgeFan(e).front();
    const Vec3Q& a = map.param(t, ev[0]);
    const Vec3Q& b = map.param(t, ev[1]);
    if (a[0] == 0 && a[1] == 0 && b[0] == 0 && b[1] == 0) out.push_back(e);
  }
  return out;
}

/// Boundary edges of parametric angle 90° in a prism with side a and height h: the vertical
/// outer corner edges (u = v = a at both ends) and the rims of the caps (w ∈ {0, h} and u = a or
/// v = a at both ends), in the chart of a tet containing them.
std::vector<EdgeId> prismRightAngleEdges(const SeamlessMap& map, int a, int h) {
  std::vector<EdgeId> out;
  for (EdgeId e : map.mesh.edges()) {
    if (!map.mesh.isBoundary(e)) continue;
    const auto& ev = map.mesh.edgeVertices(e);
    const TetId t = map.mesh.edgeFan(e).front();
    const Vec3Q& p = map.param(t, ev[0]);
    const Vec3Q& q = map.param(t, ev[1]);
    const bool corner = p[0] == a && p[1] == a && q[0] == a && q[1] == a;
    const bool cap = p[2] == q[2] && (p[2] == 0 || p[2] == h);
    const bool rim = cap && ((p[0] == a && q[0] == a) || (p[1] == a && q[1] == a));
    if (corner || rim) out.push_back(e);
  }
  return out;
}

std::vector<VertexId> prismOuterCorners(const SeamlessMap& map, int a, int h) {
  return syn::verticesWhere(map.mesh, [&](const Vec3d& p) {
    return std::abs(std::hypot(p[0], p[1]) - a * std::sqrt(2.0)) < 1e-9 &&
           (p[2] == 0.0 || p[2] == static_cast<double>(h));
  });
}

}  // namespace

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
