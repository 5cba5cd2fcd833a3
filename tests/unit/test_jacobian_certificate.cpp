// Certified positivity of the trilinear Jacobian (hex/jacobian_certificate.hpp), checked against
// an independent evaluation of det J: the trilinear map's partial derivatives written out here
// and sampled densely.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "flexhex/core/error.hpp"
#include "flexhex/hex/jacobian_certificate.hpp"
#include "flexhex/hex/quality.hpp"

namespace {

using flexhex::core::Vec3d;
using flexhex::hex::certifyHexJacobian;
using flexhex::hex::JacobianVerdict;
using Corners = std::array<Vec3d, 8>;

/// Local offsets of the VTK corners, written out (not taken from the library).
constexpr std::array<std::array<int, 3>, 8> kOffsets{
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

Corners unitCube() {
  Corners p;
  for (std::size_t c = 0; c < 8; ++c) p[c] = Vec3d(kOffsets[c][0], kOffsets[c][1], kOffsets[c][2]);
  return p;
}

/// det J of the trilinear map at (u, v, w), from x = Σ_c p_c Π_a (o_ca ? t_a : 1 − t_a).
double detJ(const Corners& p, double u, double v, double w) {
  const std::array<double, 3> t{u, v, w};
  std::array<Vec3d, 3> d{};
  for (std::size_t c = 0; c < 8; ++c)
    for (std::size_t a = 0; a < 3; ++a) {
      double f = kOffsets[c][a] ? 1.0 : -1.0;  // d/dt_a of the factor along a
      for (std::size_t b = 0; b < 3; ++b)
        if (b != a) f *= kOffsets[c][b] ? t[b] : 1 - t[b];
      d[a] += p[c] * f;
    }
  return tripleProduct(d[0], d[1], d[2]);
}

/// The minimum of det J over an n³ grid on the closed unit cube.
double sampledMin(const Corners& p, int n = 40) {
  double m = detJ(p, 0, 0, 0);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) m = std::min(m, detJ(p, 1.0 * i / n, 1.0 * j / n, 1.0 * k / n));
  return m;
}

/// The cube with its top face turned by `degrees` about the vertical axis through its centre.
/// Every horizontal section is a square (a blend of a square and its rotation), so det J > 0
/// everywhere for a twist below 180°; at 180° the centre is singular.
Corners twisted(double degrees) {
  Corners p = unitCube();
  const double t = degrees * std::numbers::pi / 180;
  for (std::size_t c = 4; c < 8; ++c) {
    const double x = p[c][0] - 0.5, y = p[c][1] - 0.5;
    p[c] =
        Vec3d(0.5 + std::cos(t) * x - std::sin(t) * y, 0.5 + std::sin(t) * x + std::cos(t) * y, 1);
  }
  return p;
}

/// A folded hex: along the edge from corner 0 to corner 1, the v edge turns from +y to −2y and
/// the w edge from +z to −z/2, so det J(u, 0, 0) = (1 − 3u)(1 − 3u/2): 1 at both ends,
/// negative for 1/3 < u < 2/3 (−1/8 at u = 1/2). Corners 6 and 7 were chosen (by a random
/// search, then rounded) so that all 8 corners and the centre have scaled Jacobian > 0.26.
Corners folded() {
  Corners p = unitCube();
  p[2] = Vec3d(1, -2, 0);
  p[5] = Vec3d(1, 0, -0.5);
  p[6] = Vec3d(0.25, -1, -2);
  p[7] = Vec3d(0.25, 1, 0.5);
  return p;
}

double bernsteinValue(const flexhex::hex::JacobianBernstein& b, double u, double v, double w) {
  auto beta = [](int i, double t) {
    return i == 0 ? (1 - t) * (1 - t) : i == 1 ? 2 * t * (1 - t) : t * t;
  };
  double s = 0;
  for (int a = 0; a < 3; ++a)
    for (int bb = 0; bb < 3; ++bb)
      for (int c = 0; c < 3; ++c)
        s +=
            b[static_cast<std::size_t>(a + 3 * bb + 9 * c)] * beta(a, u) * beta(bb, v) * beta(c, w);
  return s;
}

TEST(JacobianBernstein, ReproducesTheJacobianDeterminantEverywhere) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.4, 0.4);
  for (int trial = 0; trial < 20; ++trial) {
    Corners p = unitCube();
    for (Vec3d& x : p) x += Vec3d(jitter(rng), jitter(rng), jitter(rng));
    const auto b = flexhex::hex::jacobianBernstein(p);
    for (int i = 0; i <= 6; ++i)
      for (int j = 0; j <= 6; ++j)
        for (int k = 0; k <= 6; ++k) {
          const double u = i / 6.0, v = j / 6.0, w = k / 6.0;
          EXPECT_NEAR(bernsteinValue(b, u, v, w), detJ(p, u, v, w), 1e-12)
              << "trial " << trial << " at " << u << " " << v << " " << w;
        }
    // Corner coefficients are the corner Jacobians.
    for (std::size_t c = 0; c < 8; ++c) {
      const auto& o = kOffsets[c];
      EXPECT_NEAR(b[static_cast<std::size_t>(2 * o[0] + 6 * o[1] + 18 * o[2])],
                  detJ(p, o[0], o[1], o[2]), 1e-12);
    }
  }
}

TEST(JacobianCertificate, CertifiesACubeFromItsCoefficientsAlone) {
  Corners p = unitCube();
  for (Vec3d& x : p) x = Vec3d(3 * x[0] + 1e6, 0.5 * x[1] - 2, 1e-3 * x[2]);  // box, far away
  const auto c = certifyHexJacobian(p);
  EXPECT_EQ(c.verdict, JacobianVerdict::kPositive);
  EXPECT_EQ(c.boxes, 1);
  EXPECT_EQ(c.maxDepth, 0);
}

TEST(JacobianCertificate, RejectsAnInvertedHexAtItsCorners) {
  Corners p = unitCube();
  for (Vec3d& x : p) x[2] = -x[2];  // mirrored: det J = −1 everywhere
  const auto c = certifyHexJacobian(p);
  EXPECT_EQ(c.verdict, JacobianVerdict::kNonPositive);
  EXPECT_EQ(c.boxes, 1);
  EXPECT_LT(flexhex::hex::scaledJacobian(p), 0);
}

TEST(JacobianCertificate, FindsANegativeJacobianInsideAHexWithGoodCornersAndCentre) {
  const Corners p = folded();
  // What the scaled Jacobian sees (8 corners and the centre) is fine ...
  EXPECT_GT(flexhex::hex::scaledJacobian(p), 0.26);
  // ... but dense sampling finds det J < 0 inside.
  EXPECT_LT(sampledMin(p), -0.1);
  EXPECT_LT(detJ(p, 0.5, 0, 0), 0);  // on the folded edge
  const auto c = certifyHexJacobian(p);
  EXPECT_EQ(c.verdict, JacobianVerdict::kNonPositive);
  EXPECT_GT(c.boxes, 1);  // the corners alone do not show it
}

TEST(JacobianCertificate, SubdivisionCertifiesATwistedHexTheRootCoefficientsCannot) {
  for (double degrees : {90.0, 120.0, 150.0}) {
    const Corners p = twisted(degrees);
    const auto b = flexhex::hex::jacobianBernstein(p);
    EXPECT_LE(*std::min_element(b.begin(), b.end()), 0) << degrees;  // root is not enough
    EXPECT_GT(sampledMin(p, 20), 0) << degrees;                      // but det J > 0
    const auto c = certifyHexJacobian(p);
    EXPECT_EQ(c.verdict, JacobianVerdict::kPositive) << degrees;
    EXPECT_GT(c.boxes, 1) << degrees;
    // Without subdivision it stays undecided (never a wrong verdict).
    flexhex::hex::JacobianCertificateOptions none;
    none.maxDepth = 0;
    EXPECT_EQ(certifyHexJacobian(p, none).verdict, JacobianVerdict::kUndecided) << degrees;
  }
}

TEST(JacobianCertificate, FindsTheSingularCentreOfAHalfTurnTwist) {
  // At 180° the section at mid-height collapses to a point: det J = 0 at the centre only, a
  // corner of the first octants.
  const auto c = certifyHexJacobian(twisted(180));
  EXPECT_EQ(c.verdict, JacobianVerdict::kNonPositive);
  EXPECT_EQ(c.maxDepth, 1);
}

TEST(JacobianCertificate, CountsVerdictsOverAMesh) {
  flexhex::mesh::HexMesh m;
  for (const Corners& p : {unitCube(), folded(), twisted(150)}) {
    flexhex::mesh::HexMesh::Hex hex{};
    for (std::size_t c = 0; c < 8; ++c) {
      hex[c] = static_cast<std::uint32_t>(m.positions.size());
      m.positions.push_back(p[c]);
    }
    m.hexes.push_back(hex);
  }
  const auto r = flexhex::hex::certifyMeshJacobians(m);
  EXPECT_EQ(r.certified, 2u);
  EXPECT_EQ(r.negative, 1u);
  EXPECT_EQ(r.uncertified, 0u);
  EXPECT_EQ(r.subdivided, 2u);
  EXPECT_FALSE(r.allCertified());
  ASSERT_EQ(r.verdict.size(), 3u);
  EXPECT_EQ(r.verdict[1], JacobianVerdict::kNonPositive);

  flexhex::hex::JacobianCertificateOptions shallow;
  shallow.maxDepth = 0;
  const auto s = flexhex::hex::certifyMeshJacobians(m, shallow);
  EXPECT_EQ(s.certified, 1u);
  EXPECT_EQ(s.uncertified + s.negative, 2u);

  m.hexes[2][3] = 99;
  try {
    (void)flexhex::hex::certifyMeshJacobians(m);
    ADD_FAILURE() << "no error";
  } catch (const flexhex::core::Error& e) {
    EXPECT_EQ(e.code(), flexhex::core::ErrorCode::kInvalidArgument);
    EXPECT_NE(e.message().find("hex 2 refers to vertex 99"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(flexhex::hex::certifyMeshJacobians({}).allCertified());
}

}  // namespace
