// Whole-mesh untangling (hex/global_untangle.hpp) and the L-BFGS minimiser (hex/lbfgs.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "built_tmesh.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/hex/detail/lbfgs.hpp"
#include "flexhex/hex/hex_connectivity.hpp"
#include "flexhex/hex/placement.hpp"
#include "flexhex/hex/quality.hpp"
#include "flexhex/hex/untangle.hpp"

namespace {

using namespace flexhex;
using core::Vec3d;
using flexhex::testing::build;
using flexhex::testing::Built;
using flexhex::testing::featureBox;

/// The box's hex mesh at k hexes per unit length (its identity map has integer lengths).
hex::PlacedHexMesh place(const Built& b, long k) {
  quant::Quantization q = flexhex::testing::seamlessLengths(b.tm);
  for (long& x : q) x *= k;
  return hex::placeHexMesh(b.map, b.tm, q, hex::buildHexConnectivity(b.tm, q));
}

std::size_t vertexAt(const hex::PlacedHexMesh& p, const Vec3d& x) {
  for (std::size_t v = 0; v < p.mesh.positions.size(); ++v)
    if (p.mesh.positions[v] == x) return v;
  ADD_FAILURE() << "no vertex at " << x;
  return 0;
}

/// Coordinates of x within 1e-9 of 0 or `side` (the box's faces).
int onBoxFaces(const Vec3d& x, double side) {
  int n = 0;
  for (std::size_t a = 0; a < 3; ++a)
    if (std::abs(x[a]) < 1e-9 || std::abs(x[a] - side) < 1e-9) ++n;
  return n;
}

// A quadratic with minimum at (1, −2, 3), through a retraction that keeps the third coordinate
// on the plane z = 3 (like a surface vertex): L-BFGS must reach the constrained minimum.
class PlaneQuadratic final : public hex::LbfgsProblem {
 public:
  void retract(const Eigen::VectorXd& x, const Eigen::VectorXd& d,
               Eigen::VectorXd& trial) override {
    trial = x + d;
    trial[2] = 3;
  }
  double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    const Eigen::Vector3d c(1, -2, 5);  // unconstrained minimum off the plane
    const Eigen::Vector3d w(1, 10, 1);
    g = (2 * w.array() * (x - c).array()).matrix();
    g[2] = 0;  // tangent part only
    return (w.array() * (x - c).array().square()).sum();
  }
  void tangent(Eigen::VectorXd& d) const override { d[2] = 0; }
};

TEST(Lbfgs, ReachesTheMinimumOnAConstraintPlane) {
  PlaneQuadratic problem;
  Eigen::VectorXd x(3);
  x << 7, 4, 3;
  const hex::LbfgsResult r = hex::minimizeLbfgs(problem, x);
  EXPECT_EQ(r.stop, hex::LbfgsStop::kConverged);
  EXPECT_NEAR(x[0], 1, 1e-5);
  EXPECT_NEAR(x[1], -2, 1e-5);
  EXPECT_EQ(x[2], 3);
  EXPECT_LT(r.energy, r.initialEnergy);
}

TEST(Lbfgs, ReportsItsIterationCap) {
  PlaneQuadratic problem;
  Eigen::VectorXd x(3);
  x << 7, 4, 3;
  hex::LbfgsOptions o;
  o.maxIterations = 1;
  EXPECT_EQ(hex::minimizeLbfgs(problem, x, o).stop, hex::LbfgsStop::kIterationCap);
}

TEST(HexGlobalUntangle, UntanglesAndKeepsFeaturesOnTheirCurvesAndSurfaces) {
  const Built b = featureBox(2, 2, 2);
  hex::PlacedHexMesh p = place(b, 2);  // 4×4×4 cubes of side 1/2 on [0, 2]³
  const std::vector<Vec3d> original = p.mesh.positions;
  const std::size_t interior = vertexAt(p, Vec3d(0.5, 0.5, 0.5));
  const std::size_t interior2 = vertexAt(p, Vec3d(1.5, 1.0, 1.0));
  const std::size_t onFace = vertexAt(p, Vec3d(1.0, 1.0, 0.0));
  const std::size_t onEdge = vertexAt(p, Vec3d(1.0, 0.0, 0.0));
  ASSERT_EQ(p.constraint[interior], hex::VertexConstraint::kFree);
  ASSERT_EQ(p.constraint[onFace], hex::VertexConstraint::kSurface);
  ASSERT_EQ(p.constraint[onEdge], hex::VertexConstraint::kFeatureCurve);
  // Interior vertices far through their neighbours, a face vertex along its face past the
  // next one, an edge vertex along its edge past the next one.
  p.mesh.positions[interior] = Vec3d(1.4, 1.3, 1.2);
  p.mesh.positions[interior2] = Vec3d(0.3, 0.6, 0.4);
  p.mesh.positions[onFace] = Vec3d(1.45, 0.4, 0.0);
  p.mesh.positions[onEdge] = Vec3d(1.7, 0.0, 0.0);
  ASSERT_GT(hex::measureQuality(p.mesh).nonPositive, 2u);

  const hex::ImproveReport r = hex::improveHexMesh(p, b.map, b.tm);
  EXPECT_EQ(r.method, hex::UntangleMethod::kGlobal);
  EXPECT_GT(r.invertedBefore, 2u);
  EXPECT_EQ(r.invertedAfter, 0u);
  EXPECT_EQ(r.unrepairable, 0u);
  EXPECT_FALSE(r.hitCap);
  EXPECT_GT(r.iterations, 0);
  EXPECT_GT(r.epsilonUpdates, 0);
  EXPECT_EQ(r.escapeRounds, 0);  // the continuation untangled it: no escape
  const hex::HexQuality q = hex::measureQuality(p.mesh);
  EXPECT_EQ(q.nonPositive, 0u);
  EXPECT_DOUBLE_EQ(q.minScaledJacobian, r.minScaledJacobianAfter);
  // The quality phases take the box back close to its cube grid.
  EXPECT_GT(q.minScaledJacobian, 0.9);
  for (std::size_t v = 0; v < original.size(); ++v) {
    const Vec3d& x = p.mesh.positions[v];
    switch (p.constraint[v]) {
      case hex::VertexConstraint::kFeatureNode:
        EXPECT_EQ(x, original[v]);
        break;
      case hex::VertexConstraint::kFeatureCurve:
        EXPECT_GE(onBoxFaces(x, 2), 2) << x;  // on a box edge
        break;
      case hex::VertexConstraint::kSurface:
        EXPECT_GE(onBoxFaces(x, 2), 1) << x;  // on a box face
        break;
      case hex::VertexConstraint::kFree:
        for (std::size_t a = 0; a < 3; ++a) EXPECT_TRUE(x[a] > 0 && x[a] < 2) << x;
        break;
    }
  }
  // The edge vertex slid back along its own edge (y = z = 0), the face vertex on z = 0.
  EXPECT_NEAR(p.mesh.positions[onEdge][1], 0.0, 1e-12);
  EXPECT_NEAR(p.mesh.positions[onEdge][2], 0.0, 1e-12);
  EXPECT_LT(p.mesh.positions[onEdge][0], 1.5);
  EXPECT_NEAR(p.mesh.positions[onFace][2], 0.0, 1e-12);
}

// Phase 1 held to one ε update of one L-BFGS iteration cannot undo two interior vertices
// pushed through their neighbours, so the hexes stay inverted without the escape; the escape's
// Laplacian re-initialisation of the inverted hexes' neighbourhood unfolds them (on this grid
// the uniform cube grid is its fixed point) and the continuation there finds nothing inverted.
TEST(HexGlobalUntangle, TheLocalEscapeUnfoldsWhatTheContinuationLeftInverted) {
  const Built b = featureBox(2, 2, 2);
  hex::PlacedHexMesh start = place(b, 2);
  start.mesh.positions[vertexAt(start, Vec3d(0.5, 0.5, 0.5))] = Vec3d(1.4, 1.3, 1.2);
  start.mesh.positions[vertexAt(start, Vec3d(1.5, 1.0, 1.0))] = Vec3d(0.3, 0.6, 0.4);
  ASSERT_GT(hex::measureQuality(start.mesh).nonPositive, 2u);
  hex::ImproveOptions o;
  o.maxEpsilonUpdates = 1;
  o.untangleIterations = 1;

  o.escapeRounds = 0;
  hex::PlacedHexMesh without = start;
  const hex::ImproveReport r0 = hex::improveHexMesh(without, b.map, b.tm, o);
  EXPECT_GT(r0.invertedAfter, 0u);
  EXPECT_EQ(r0.escapeRounds, 0);
  EXPECT_TRUE(r0.hitCap);

  o.escapeRounds = 4;
  hex::PlacedHexMesh with = start;
  const hex::ImproveReport r = hex::improveHexMesh(with, b.map, b.tm, o);
  EXPECT_EQ(r.invertedAfter, 0u);
  EXPECT_GE(r.escapeRounds, 1);
  EXPECT_EQ(r.escapesKept, 1);
  bool listed = false;
  for (const auto& phase : r.phases) listed = listed || phase.find("escape 1") != phase.npos;
  EXPECT_TRUE(listed);
  const hex::HexQuality q = hex::measureQuality(with.mesh);
  EXPECT_EQ(q.nonPositive, 0u);
  EXPECT_GT(q.minScaledJacobian, 0.9);
  // Features are kept through the smoothing: every vertex on its curve or surface.
  for (std::size_t v = 0; v < with.mesh.positions.size(); ++v) {
    const Vec3d& x = with.mesh.positions[v];
    switch (with.constraint[v]) {
      case hex::VertexConstraint::kFeatureNode:
        EXPECT_EQ(x, start.mesh.positions[v]);
        break;
      case hex::VertexConstraint::kFeatureCurve:
        EXPECT_GE(onBoxFaces(x, 2), 2) << x;
        break;
      case hex::VertexConstraint::kSurface:
        EXPECT_GE(onBoxFaces(x, 2), 1) << x;
        break;
      case hex::VertexConstraint::kFree:
        break;
    }
  }
}

TEST(HexGlobalUntangle, RaisesMinimumAndMeanQualityOfAValidMesh) {
  const Built b = featureBox(2, 2, 2);
  hex::PlacedHexMesh p = place(b, 2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  for (std::size_t v = 0; v < p.mesh.positions.size(); ++v)
    if (p.constraint[v] == hex::VertexConstraint::kFree)
      for (std::size_t a = 0; a < 3; ++a) p.mesh.positions[v][a] += jitter(rng);
  const hex::HexQuality before = hex::measureQuality(p.mesh);
  ASSERT_EQ(before.nonPositive, 0u);
  ASSERT_LT(before.minScaledJacobian, 0.9);

  const hex::ImproveReport r = hex::improveHexMesh(p, b.map, b.tm);
  EXPECT_EQ(r.epsilonUpdates, 0);  // nothing to untangle
  EXPECT_FALSE(r.hitCap);
  const hex::HexQuality after = hex::measureQuality(p.mesh);
  EXPECT_GT(after.minScaledJacobian, before.minScaledJacobian + 0.1);
  EXPECT_GT(after.meanScaledJacobian, before.meanScaledJacobian);
  EXPECT_GT(after.minScaledJacobian, 0.95);

  // Without the quality phases the valid mesh is left as it is.
  hex::PlacedHexMesh untouched = place(b, 2);
  untouched.mesh.positions = p.mesh.positions;
  hex::ImproveOptions o;
  o.optimizeQuality = false;
  EXPECT_EQ(hex::improveHexMesh(untouched, b.map, b.tm, o).iterations, 0);
}

TEST(HexGlobalUntangle, AFlatHexWithFixedCornersIsReportedUnrepairable) {
  const Built b = featureBox(1, 1, 1);
  hex::PlacedHexMesh p = place(b, 1);  // one hex, its 8 corners the box's corners
  ASSERT_EQ(p.mesh.numHexes(), 1u);
  for (hex::VertexConstraint c : p.constraint) ASSERT_EQ(c, hex::VertexConstraint::kFeatureNode);
  for (Vec3d& x : p.mesh.positions) x[2] = 0;  // squashed flat
  const std::vector<Vec3d> flat = p.mesh.positions;
  const hex::ImproveReport r = hex::improveHexMesh(p, b.map, b.tm);
  EXPECT_EQ(r.invertedAfter, 1u);
  EXPECT_EQ(r.unrepairable, 1u);
  EXPECT_EQ(r.movableVertices, 0u);
  EXPECT_EQ(p.mesh.positions, flat);
}

TEST(HexGlobalUntangle, ReportsItsIterationCap) {
  const Built b = featureBox(2, 2, 2);
  hex::PlacedHexMesh p = place(b, 2);
  p.mesh.positions[vertexAt(p, Vec3d(0.5, 0.5, 0.5))] = Vec3d(1.4, 1.3, 1.2);
  hex::ImproveOptions o;
  o.maxIterations = 2;
  const hex::ImproveReport r = hex::improveHexMesh(p, b.map, b.tm, o);
  EXPECT_TRUE(r.hitCap);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.front().find("cap"), std::string::npos) << r.notes.front();
}

/// The box's grid of cubes of side 1/2 with the free vertex nearest `kick` pushed by `by` (its
/// hexes poor), then graded along each axis onto the same box (x ↦ 4 (x/4)^(1 + grading)): hexes
/// of unequal volume, whose energy optimum is elsewhere, as on a placed mesh.
hex::PlacedHexMesh driftingGrid(const Built& b, double grading, const Vec3d& kick,
                                const Vec3d& by) {
  hex::PlacedHexMesh p = place(b, 2);
  std::size_t nearest = 0;
  double d2 = 1e300;
  for (std::size_t v = 0; v < p.mesh.positions.size(); ++v) {
    if (p.constraint[v] != hex::VertexConstraint::kFree) continue;
    const Vec3d e = p.mesh.positions[v] - kick;
    if (core::dot(e, e) < d2) {
      d2 = core::dot(e, e);
      nearest = v;
    }
  }
  p.mesh.positions[nearest] += by;
  for (Vec3d& x : p.mesh.positions)
    for (std::size_t a = 0; a < 3; ++a) x[a] = 4 * std::pow(x[a] / 4, 1 + grading);
  return p;
}

// Region mode (forced on this 512-hex grid): without the spring the first max-min run lets
// the region drift towards equal volumes while its pinned surroundings cannot follow, so its
// edge hexes end below the best minimum (0.47 against 0.82) and the phase stops; anchored,
// the max-min runs raise the minimum.
TEST(HexGlobalUntangle, ARegionRunThatLosesItsEdgeIsRepeatedAnchored) {
  const Built b = featureBox(4, 4, 4);
  const hex::PlacedHexMesh start = driftingGrid(b, 0.6, Vec3d(2, 2, 2), Vec3d(0.16, 0.128, 0.112));
  const hex::HexQuality q0 = hex::measureQuality(start.mesh);
  ASSERT_EQ(q0.nonPositive, 0u);
  ASSERT_LT(q0.minScaledJacobian, 0.5);
  hex::ImproveOptions o;
  o.wholeMeshHexes = 0;
  o.regionRings = 1;
  o.polishLocally = false;
  double minWithout = 0;
  for (double anchor : {0.0, 3.0}) {
    hex::PlacedHexMesh p = start;
    o.regionAnchor = anchor;
    const hex::ImproveReport r = hex::improveHexMesh(p, b.map, b.tm, o);
    const hex::HexQuality q = hex::measureQuality(p.mesh);
    EXPECT_EQ(q.nonPositive, 0u);
    EXPECT_GT(q.minScaledJacobian, q0.minScaledJacobian);
    if (anchor == 0) {
      EXPECT_EQ(r.anchoredRuns, 0);
      minWithout = q.minScaledJacobian;
      continue;
    }
    EXPECT_GT(r.anchoredRuns, 0);
    bool listed = false;
    for (const auto& phase : r.phases) listed = listed || phase.find("anchored") != phase.npos;
    EXPECT_TRUE(listed);
    EXPECT_GT(q.minScaledJacobian, minWithout + 0.03);
  }

  // The whole mesh (at most wholeMeshHexes hexes) has no pinned edge: no second run, the same
  // positions with and without the spring.
  hex::PlacedHexMesh with = start, without = start;
  o.wholeMeshHexes = hex::ImproveOptions{}.wholeMeshHexes;
  o.regionAnchor = 3;
  EXPECT_EQ(hex::improveHexMesh(with, b.map, b.tm, o).anchoredRuns, 0);
  o.regionAnchor = 0;
  (void)hex::improveHexMesh(without, b.map, b.tm, o);
  EXPECT_EQ(with.mesh.positions, without.mesh.positions);
}

TEST(HexLocalUntangle, StillAvailableAndRepairs) {
  const Built b = featureBox(2, 2, 2);
  hex::PlacedHexMesh p = place(b, 2);
  p.mesh.positions[vertexAt(p, Vec3d(0.5, 0.5, 0.5))] = Vec3d(1.4, 1.3, 1.2);
  hex::ImproveOptions o;
  o.method = hex::UntangleMethod::kLocal;
  const hex::ImproveReport r = hex::improveHexMesh(p, b.map, b.tm, o);
  EXPECT_EQ(r.method, hex::UntangleMethod::kLocal);
  EXPECT_GT(r.sweeps, 0);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.invertedAfter, 0u);
}

}  // namespace
