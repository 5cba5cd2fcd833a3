// Hex-mesh geometry: placement through the seamless map, feature projection, untangling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "built_tmesh.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/hex/detail/hex_energy.hpp"
#include "flexhex/hex/feature_projection.hpp"
#include "flexhex/hex/hex_connectivity.hpp"
#include "flexhex/hex/jacobian_certificate.hpp"
#include "flexhex/hex/placement.hpp"
#include "flexhex/hex/quality.hpp"
#include "flexhex/hex/untangle.hpp"
#include "flexhex/quant/quantize.hpp"

namespace {

using namespace flexhex;
using core::Vec3d;
using flexhex::testing::build;
using flexhex::testing::Built;
using flexhex::testing::featureBox;

hex::PlacedHexMesh place(const Built& b, const quant::Quantization& q) {
  return hex::placeHexMesh(b.map, b.tm, q, hex::buildHexConnectivity(b.tm, q));
}

/// q = the seamless lengths times k (the box's identity map has integer lengths).
quant::Quantization scaledLengths(const Built& b, long k) {
  quant::Quantization q = flexhex::testing::seamlessLengths(b.tm);
  for (long& x : q) x *= k;
  return q;
}

double distance(const Vec3d& a, const Vec3d& b) {
  const Vec3d d = a - b;
  return std::sqrt(core::dot(d, d));
}

TEST(HexPlacement, IdentityBoxGivesTheIntegerGridScaled) {
  // Box 3×2×1 cut at u = 1 into two blocks; q = 2 × lengths: hexes are cubes of side 1/2,
  // vertices at the half-integer grid, whichever element (node, arc, patch, block) they are on.
  const Built b = featureBox(3, 2, 1, {1});
  const hex::PlacedHexMesh p = place(b, scaledLengths(b, 2));
  EXPECT_EQ(p.mesh.numHexes(), 6u * 4u * 2u);
  EXPECT_EQ(p.mesh.numVertices(), 7u * 5u * 3u);
  EXPECT_EQ(p.offElement, 0u);
  for (const Vec3d& x : p.mesh.positions)
    for (std::size_t a = 0; a < 3; ++a) EXPECT_NEAR(x[a] * 2, std::round(x[a] * 2), 1e-12) << x[a];
  const hex::HexQuality q = hex::measureQuality(p.mesh);
  EXPECT_NEAR(q.minScaledJacobian, 1.0, 1e-12);
  // Classification: the 8 box corners are fixed, box-edge points slide on curves, face points
  // on surfaces, the rest is free.
  std::map<hex::VertexConstraint, int> kinds;
  for (hex::VertexConstraint c : p.constraint) ++kinds[c];
  EXPECT_EQ(kinds[hex::VertexConstraint::kFeatureNode], 8);
  EXPECT_EQ(kinds[hex::VertexConstraint::kFeatureCurve], 4 * (5 + 3 + 1));
  EXPECT_EQ(kinds[hex::VertexConstraint::kFree], 5 * 3 * 1);
  EXPECT_EQ(kinds[hex::VertexConstraint::kSurface], 7 * 5 * 3 - 8 - 36 - 15);
}

TEST(HexPlacement, PrismFeatureNodesAreExactAndHexesPositive) {
  const Built b = flexhex::testing::featurePrism(5);
  const hex::PlacedHexMesh p = place(b, flexhex::testing::seamlessLengths(b.tm));
  const hex::HexQuality q = hex::measureQuality(p.mesh);
  EXPECT_GT(q.minScaledJacobian, 0.5);
  // Every feature node vertex sits on its mesh vertex.
  const hex::HexConnectivity c =
      hex::buildHexConnectivity(b.tm, flexhex::testing::seamlessLengths(b.tm));
  std::size_t fixed = 0;
  for (core::NodeId n : b.tm.nodes.ids()) {
    if (!(b.tm.nodes[n].flags & tmesh::kNodeFeature)) continue;
    const std::size_t v = c.nodeVertex[n].index();
    EXPECT_EQ(p.constraint[v], hex::VertexConstraint::kFeatureNode);
    EXPECT_EQ(p.mesh.positions[v], b.map.mesh.position(b.tm.nodes[n].vertex));
    ++fixed;
  }
  EXPECT_EQ(fixed, 10u);  // 2k corners
}

TEST(HexProjection, ClosestPointsAgreeWithBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  auto random = [&] { return Vec3d(u(rng), u(rng), u(rng)); };
  std::vector<hex::Triangle> tris;
  for (int i = 0; i < 200; ++i) {
    const Vec3d a = random();
    tris.push_back({a, a + random() * 0.2, a + random() * 0.2});
  }
  const hex::SurfaceProjector surface(tris);
  for (int k = 0; k < 300; ++k) {
    const Vec3d p = random() * 1.5;  // some points outside the triangles' bounding box
    double best = 1e300;
    for (const hex::Triangle& t : tris)
      best = std::min(best, distance(hex::closestOnTriangle(t, p), p));
    EXPECT_NEAR(distance(surface.project(p), p), best, 1e-12);
    // A hint (any triangle, even a far one) changes nothing but the search's cost.
    Vec3d hinted;
    const std::size_t hint = static_cast<std::size_t>(k) % tris.size();
    const std::size_t nearest = surface.nearest(p, hinted, hint);
    EXPECT_NEAR(distance(hinted, p), best, 1e-12);
    EXPECT_NEAR(distance(hex::closestOnTriangle(tris[nearest], p), p), best, 1e-12);
    std::size_t again = nearest;
    EXPECT_NEAR(distance(surface.project(p, nullptr, &again), p), best, 1e-12);
    EXPECT_EQ(again, nearest);  // the answer as its own hint wins the tie
  }
  // The closest point of a triangle: inside, on an edge, at a vertex.
  const hex::Triangle t{Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(0, 1, 0)};
  EXPECT_EQ(hex::closestOnTriangle(t, Vec3d(0.25, 0.25, 3)), Vec3d(0.25, 0.25, 0));
  EXPECT_EQ(hex::closestOnTriangle(t, Vec3d(0.5, -1, 0)), Vec3d(0.5, 0, 0));
  EXPECT_EQ(hex::closestOnTriangle(t, Vec3d(-1, -1, 1)), Vec3d(0, 0, 0));
  const hex::PolylineProjector line(
      {{Vec3d(0, 0, 0), Vec3d(1, 0, 0)}, {Vec3d(1, 0, 0), Vec3d(1, 1, 0)}});
  EXPECT_EQ(line.project(Vec3d(2, 0.5, 0)), Vec3d(1, 0.5, 0));
  EXPECT_EQ(line.project(Vec3d(0.3, -4, 0)), Vec3d(0.3, 0, 0));
}

// The energy's cube root without libm: within a few ulps of 1/std::cbrt over the whole normal
// range (the seed is 3.5% off, so a missing or wrong refinement step shows), and the limits.
TEST(HexEnergy, InverseCubeRootMatchesLibm) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> exponent(-1020, 1020);
  std::uniform_real_distribution<double> unit(1, 8);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = i % 2 ? std::exp2(exponent(rng)) : unit(rng);
    const double want = 1 / std::cbrt(x);
    worst = std::max(worst, std::abs(hex::inverseCbrt(x) - want) / want);
  }
  EXPECT_LT(worst, 1e-15);
  EXPECT_EQ(hex::inverseCbrt(8.0), 0.5);
  EXPECT_EQ(hex::inverseCbrt(0.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(hex::inverseCbrt(std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_TRUE(std::isnan(hex::inverseCbrt(std::nan(""))));
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_NEAR(hex::inverseCbrt(tiny) * std::cbrt(tiny), 1.0, 1e-15);
}

TEST(HexEnergy, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.45, 0.45);
  for (int trial = 0; trial < 20; ++trial) {
    // A unit cube with its corners moved: some trials invert corners.
    std::array<Vec3d, 8> x;
    for (std::size_t k = 0; k < 8; ++k)
      x[k] = Vec3d(mesh::kHexCornerOffsets[k][0] + jitter(rng),
                   mesh::kHexCornerOffsets[k][1] + jitter(rng),
                   mesh::kHexCornerOffsets[k][2] + jitter(rng));
    const double size = 0.8, eps = trial % 2 ? 1e-2 : 0.3;
    // Both point sets: the 9 of the scaled Jacobian, and the 27 of the lattice {0, ½, 1}³.
    for (const hex::EnergyPoints points :
         {hex::EnergyPoints::kCornersAndCentre, hex::EnergyPoints::kLattice}) {
      std::array<Vec3d, 8> g;
      double minDet = 0;
      const double e = hex::hexEnergy(x, size, eps, &g, &minDet, points);
      EXPECT_DOUBLE_EQ(e, hex::hexEnergy(x, size, eps, nullptr, nullptr, points));
      EXPECT_NEAR(minDet, hex::hexMinNormalizedDet(x, size, points), 1e-12);
      auto energy = [&](const std::array<Vec3d, 8>& y) {
        return hex::hexEnergy(y, size, eps, nullptr, nullptr, points);
      };
      for (std::size_t k = 0; k < 8; ++k)
        for (std::size_t a = 0; a < 3; ++a) {
          const double h = 1e-6;
          std::array<Vec3d, 8> p = x, m = x;
          p[k][a] += h;
          m[k][a] -= h;
          const double fd = (energy(p) - energy(m)) / (2 * h);
          EXPECT_NEAR(g[k][a], fd, 1e-5 * std::max(1.0, std::abs(fd)))
              << trial << " " << k << " " << a;
        }
    }
  }
  // A unit cube of reference size 1: every normalised Jacobian is the identity.
  std::array<Vec3d, 8> cube;
  for (std::size_t k = 0; k < 8; ++k)
    cube[k] = Vec3d(mesh::kHexCornerOffsets[k][0], mesh::kHexCornerOffsets[k][1],
                    mesh::kHexCornerOffsets[k][2]);
  EXPECT_NEAR(hex::hexMinNormalizedDet(cube, 1.0), 1.0, 1e-15);
  EXPECT_NEAR(hex::hexMinNormalizedDet(cube, 1.0, hex::EnergyPoints::kLattice), 1.0, 1e-15);
}

TEST(HexEnergy, LatticePointsSeeAHexInvertedInside) {
  // A unit cube with corners 2 and 3 moved: det J is positive at the 8 corners and the centre
  // (the scaled Jacobian's points; smallest 0.1875) but −1/16 at the midpoints (1, ½, 0) and
  // (0, 1, ½) of the edges 1–2 and 3–7: the certificate refuses it, and the lattice's edge
  // midpoints see it.
  std::array<Vec3d, 8> x;
  for (std::size_t k = 0; k < 8; ++k)
    x[k] = Vec3d(mesh::kHexCornerOffsets[k][0], mesh::kHexCornerOffsets[k][1],
                 mesh::kHexCornerOffsets[k][2]);
  x[2] = Vec3d(0, 0.25, 0.5);
  x[3] = Vec3d(1, 0.5, 0.75);
  EXPECT_NEAR(hex::hexMinNormalizedDet(x, 1.0), 0.1875, 1e-12);
  EXPECT_GT(hex::scaledJacobian(x), 0);
  EXPECT_NEAR(hex::hexMinNormalizedDet(x, 1.0, hex::EnergyPoints::kLattice), -0.0625, 1e-12);
  EXPECT_EQ(hex::certifyHexJacobian(x).verdict, hex::JacobianVerdict::kNonPositive);
}

TEST(HexEnergy, DenseLatticeSeesAHexInvertedBetweenThe27Points) {
  // A fine hex of 2017_femur-shell1's block-structured mesh (flexible, layout target 1, 10⁴
  // hexes; coordinates rounded to 1e-4): positive at the 27 points of {0, ½, 1}³ (normalised
  // det ≥ 6.1e-4 at size 1) but det J ≈ −1.0e-3 at (0, 1, ¼), a point of {0, ¼, ½, ¾, 1}³.
  const std::array<Vec3d, 8> x{Vec3d(-0.757, 0.7903, 1.416),   Vec3d(-0.6409, 1.0093, 1.4086),
                               Vec3d(-0.7263, 0.9818, 1.1037), Vec3d(-0.8474, 0.7029, 1.3058),
                               Vec3d(-1.1365, 0.8394, 1.2991), Vec3d(-0.8255, 1.0738, 1.4539),
                               Vec3d(-0.8918, 1.1078, 1.3589), Vec3d(-0.7581, 0.9236, 1.1828)};
  EXPECT_GT(hex::scaledJacobian(x), 0);
  EXPECT_GT(hex::hexMinNormalizedDet(x, 1.0, hex::EnergyPoints::kLattice), 5e-4);
  EXPECT_LT(hex::hexMinNormalizedDet(x, 1.0, hex::EnergyPoints::kDenseLattice), -9e-4);
  EXPECT_EQ(hex::certifyHexJacobian(x).verdict, hex::JacobianVerdict::kNonPositive);
  // The energy's own D⁻ agrees with hexMinNormalizedDet, and its gradient is the energy's: a
  // central difference along one corner coordinate.
  double md = 0;
  std::array<Vec3d, 8> g;
  const double eps = 1e-3;
  (void)hex::hexEnergy(x, 1.0, eps, &g, &md, hex::EnergyPoints::kDenseLattice);
  EXPECT_DOUBLE_EQ(md, hex::hexMinNormalizedDet(x, 1.0, hex::EnergyPoints::kDenseLattice));
  for (std::size_t k : {0u, 4u, 6u}) {
    std::array<Vec3d, 8> plus = x, minus = x;
    const double h = 1e-7;
    plus[k][1] += h;
    minus[k][1] -= h;
    const double fd =
        (hex::hexEnergy(plus, 1.0, eps, nullptr, nullptr, hex::EnergyPoints::kDenseLattice) -
         hex::hexEnergy(minus, 1.0, eps, nullptr, nullptr, hex::EnergyPoints::kDenseLattice)) /
        (2 * h);
    EXPECT_NEAR(g[k][1], fd, 1e-4 * std::max(1.0, std::abs(fd))) << k;
  }
}

TEST(HexUntangle, RepairsInvertedHexesAndKeepsFeatures) {
  const Built b = featureBox(2, 2, 2);
  hex::PlacedHexMesh p = place(b, scaledLengths(b, 2));  // 4×4×4 cubes of side 1/2
  const std::vector<Vec3d> original = p.mesh.positions;
  // Push an interior vertex far through its neighbours, and a face vertex along its face.
  std::size_t interior = 0, onFace = 0;
  for (std::size_t v = 0; v < original.size(); ++v) {
    if (original[v] == Vec3d(0.5, 0.5, 0.5)) interior = v;
    if (original[v] == Vec3d(1.0, 1.0, 0.0)) onFace = v;
  }
  ASSERT_EQ(p.constraint[interior], hex::VertexConstraint::kFree);
  ASSERT_EQ(p.constraint[onFace], hex::VertexConstraint::kSurface);
  p.mesh.positions[interior] = Vec3d(1.4, 1.3, 1.2);
  p.mesh.positions[onFace] = Vec3d(1.45, 0.4, 0.0);
  ASSERT_GT(hex::measureQuality(p.mesh).nonPositive, 0u);

  const hex::ImproveReport r = hex::improveHexMesh(p, b.map, b.tm);
  EXPECT_GT(r.invertedBefore, 0u);
  EXPECT_EQ(r.invertedAfter, 0u);
  const hex::HexQuality q = hex::measureQuality(p.mesh);
  EXPECT_EQ(q.nonPositive, 0u);
  EXPECT_GE(q.minScaledJacobian, r.minScaledJacobianAfter - 1e-12);
  for (std::size_t v = 0; v < original.size(); ++v) {
    const Vec3d& x = p.mesh.positions[v];
    switch (p.constraint[v]) {
      case hex::VertexConstraint::kFeatureNode:
        EXPECT_EQ(x, original[v]);
        break;
      case hex::VertexConstraint::kFeatureCurve: {
        // A box edge: two coordinates stay at 0 or 2.
        int onBounds = 0;
        for (std::size_t a = 0; a < 3; ++a)
          if (std::abs(x[a]) < 1e-12 || std::abs(x[a] - 2) < 1e-12) ++onBounds;
        EXPECT_GE(onBounds, 2);
        break;
      }
      case hex::VertexConstraint::kSurface: {
        int onBounds = 0;
        for (std::size_t a = 0; a < 3; ++a)
          if (std::abs(x[a]) < 1e-12 || std::abs(x[a] - 2) < 1e-12) ++onBounds;
        EXPECT_GE(onBounds, 1);
        break;
      }
      case hex::VertexConstraint::kFree:
        for (std::size_t a = 0; a < 3; ++a) EXPECT_TRUE(x[a] > 0 && x[a] < 2);
        break;
    }
  }
  // The face vertex stayed on its face (z = 0).
  EXPECT_NEAR(p.mesh.positions[onFace][2], 0.0, 1e-12);
}

TEST(HexUntangle, NeverReturnsAWorseMesh) {
  const Built b = featureBox(2, 1, 1);
  hex::PlacedHexMesh p = place(b, scaledLengths(b, 3));
  const double before = hex::measureQuality(p.mesh).minScaledJacobian;
  const hex::ImproveReport r = hex::improveHexMesh(p, b.map, b.tm);
  EXPECT_EQ(r.sweeps, 0);  // nothing below the threshold: untouched
  EXPECT_DOUBLE_EQ(hex::measureQuality(p.mesh).minScaledJacobian, before);
}

}  // namespace
