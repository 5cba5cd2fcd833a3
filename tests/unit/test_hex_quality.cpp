// Hex element quality: the scaled Jacobian (Verdict's definition: 8 corners and the centre).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "flexhex/core/error.hpp"
#include "flexhex/hex/quality.hpp"

namespace {

using namespace flexhex;
using core::Vec3d;
using Corners = std::array<Vec3d, 8>;

constexpr double kTol = 1e-12;

/// The box [0,sx]×[0,sy]×[0,sz] in VTK corner order.
Corners box(double sx = 1, double sy = 1, double sz = 1) {
  Corners p;
  for (int c = 0; c < 8; ++c) {
    const auto& o = mesh::kHexCornerOffsets[c];
    p[c] = Vec3d(sx * o[0], sy * o[1], sz * o[2]);
  }
  return p;
}

Corners map(Corners p, const std::function<Vec3d(const Vec3d&)>& f) {
  for (Vec3d& v : p) v = f(v);
  return p;
}

/// Rotation by `angle` about the unit vector `k` (Rodrigues).
Vec3d rotate(const Vec3d& v, const Vec3d& k, double angle) {
  return v * std::cos(angle) + cross(k, v) * std::sin(angle) +
         k * (dot(k, v) * (1 - std::cos(angle)));
}

/// The unit square centred on the z axis at the bottom, the same square turned by `phi` about
/// the z axis at height h on top.
Corners twisted(double phi, double h) {
  const Vec3d z(0, 0, 1);
  return map(box(), [&](const Vec3d& v) {
    const Vec3d centred(v[0] - 0.5, v[1] - 0.5, 0);
    return v[2] == 0 ? centred : rotate(centred, z, phi) + z * h;
  });
}

TEST(HexQuality, UnitCubeIsOne) {
  EXPECT_EQ(hex::scaledJacobian(box()), 1.0);
  EXPECT_EQ(hex::minCornerJacobian(box()), 1.0);
}

TEST(HexQuality, ScaledTranslatedRotatedCubeIsStillOne) {
  const Vec3d axis = Vec3d(1, 2, 3) * (1 / std::sqrt(14.0));
  const Corners moved =
      map(box(), [&](const Vec3d& v) { return rotate(v * 3.5, axis, 0.7) + Vec3d(10, -4, 7); });
  EXPECT_NEAR(hex::scaledJacobian(moved), 1.0, kTol);
  EXPECT_LE(hex::scaledJacobian(moved), 1.0);
  // The unscaled determinant keeps the size: edge³.
  EXPECT_NEAR(hex::minCornerJacobian(moved), 3.5 * 3.5 * 3.5, 1e-10);

  // Any box is 1 as well: the measure is about angles, not aspect ratio.
  EXPECT_EQ(hex::scaledJacobian(box(1, 2, 5)), 1.0);
  EXPECT_EQ(hex::minCornerJacobian(box(1, 2, 5)), 10.0);
}

TEST(HexQuality, ShearedHexHasTheAnalyticValue) {
  // x(u,v,w) = u·e1 + v·e2 + w·e3 with e1 = (1,0,0), e2 = (0,1,0), e3 = (tan θ, 0, 1): the map
  // is affine, so the Jacobian is [e1 e2 e3] at every corner and (×4) at the centre. Its
  // determinant is 1 (shear keeps volume) and |e3| = 1/cos θ, so the scaled Jacobian is cos θ.
  const double theta = std::numbers::pi / 6;
  const Corners sheared =
      map(box(), [&](const Vec3d& v) { return v + Vec3d(std::tan(theta) * v[2], 0, 0); });
  EXPECT_NEAR(hex::scaledJacobian(sheared), std::sqrt(3.0) / 2, kTol);
  EXPECT_NEAR(hex::minCornerJacobian(sheared), 1.0, kTol);

  // Sheared in two directions: e2 = (s,1,0), e3 = (0,t,1); det stays 1, so
  // q = 1/(|e2||e3|) = 1/√((1+s²)(1+t²)) = 1/√(1.25 · 4) for s = 1/2, t = √3.
  const Corners twice = map(box(), [&](const Vec3d& v) {
    return Vec3d(v[0] + 0.5 * v[1], v[1] + std::sqrt(3.0) * v[2], v[2]);
  });
  EXPECT_NEAR(hex::scaledJacobian(twice), 1 / std::sqrt(5.0), kTol);
}

TEST(HexQuality, TaperedHexHasTheAnalyticValue) {
  // Unit cube with the top edge at x = 1 moved out by 1/2: not affine. At the corners on that
  // side the vertical edge is (1/2, 0, 1) against orthogonal edges along x and y, so
  // q = 1/|(1/2,0,1)| = 2/√5 there; corners at x = 0 keep 1. The centre axes are
  // X1 = 2·(1,0,0) + 2·(3/2,0,0) = (5,0,0), X2 = (0,4,0), X3 = 2·(0,0,1) + 2·(1/2,0,1) = (1,0,4):
  // det/lengths = 80/(5·4·√17) = 4/√17 > 2/√5, so the corners decide.
  Corners p = box();
  p[5][0] = p[6][0] = 1.5;
  EXPECT_NEAR(hex::scaledJacobian(p), 2 / std::sqrt(5.0), kTol);
}

TEST(HexQuality, TwistedHexMatchesTheFormula) {
  // Top face turned by φ about the vertical axis through the centre, height h. Every corner sees
  // two orthogonal unit edges in its face and a vertical edge e with vertical part h and
  // horizontal part R(φ)p − p, |R(φ)p − p| = 2·(1/√2)·sin(φ/2) for the corner p at radius 1/√2:
  // q = h / √(h² + 2 sin²(φ/2)). The centre axes stay orthogonal (X1 = 2(1+cos φ, sin φ, 0),
  // X2 = 2(−sin φ, 1+cos φ, 0), X3 = (0,0,4h)), so they give 1 and do not decide.
  const double phi = std::numbers::pi / 2, h = 1;
  const double s = std::sin(phi / 2);
  EXPECT_NEAR(hex::scaledJacobian(twisted(phi, h)), h / std::sqrt(h * h + 2 * s * s), kTol);
  EXPECT_NEAR(hex::scaledJacobian(twisted(phi, h)), 1 / std::sqrt(2.0), kTol);
}

TEST(HexQuality, CentreCatchesTheHalfTurnedHex) {
  // Turned by 180° (exact coordinates: the top corners are the bottom ones negated), the four
  // vertical edges all pass through the centre: the map is singular there (X1 = X2 = 0) although
  // every corner alone looks fine (h/√(h²+2) by the formula above). Verdict evaluates the centre
  // for exactly this reason, and so do we.
  const double h = std::sqrt(2.0);
  Corners p = box();
  for (int c = 0; c < 4; ++c) {
    p[c] = Vec3d(p[c][0] - 0.5, p[c][1] - 0.5, 0);
    p[c + 4] = Vec3d(-p[c][0], -p[c][1], h);
  }
  EXPECT_EQ(hex::scaledJacobian(p), 0.0);
  EXPECT_NEAR(hex::minCornerJacobian(p), h, kTol);  // each corner: det = h > 0
  // The same hex turned by slightly less than 180° is valid at the centre: the corners decide.
  const double phi = std::numbers::pi * 0.99;
  const double s = std::sin(phi / 2);
  EXPECT_NEAR(hex::scaledJacobian(twisted(phi, h)), h / std::sqrt(h * h + 2 * s * s), kTol);
}

TEST(HexQuality, MirroredHexIsNegative) {
  // x → −x keeps the corner order but makes the local frame left-handed: every corner has
  // columns (−1,0,0), (0,1,0), (0,0,1).
  const Corners mirrored = map(box(), [](const Vec3d& v) { return Vec3d(-v[0], v[1], v[2]); });
  EXPECT_EQ(hex::scaledJacobian(mirrored), -1.0);
  EXPECT_EQ(hex::minCornerJacobian(mirrored), -1.0);
  // The same by connectivity: top and bottom faces swapped.
  const Corners c = box();
  const Corners swapped{c[4], c[5], c[6], c[7], c[0], c[1], c[2], c[3]};
  EXPECT_EQ(hex::scaledJacobian(swapped), -1.0);
  // A mirrored sheared hex: −cos θ.
  const Corners shearedMirror = map(box(), [](const Vec3d& v) {
    return Vec3d(-(v[0] + std::tan(std::numbers::pi / 6) * v[2]), v[1], v[2]);
  });
  EXPECT_NEAR(hex::scaledJacobian(shearedMirror), -std::sqrt(3.0) / 2, kTol);
}

TEST(HexQuality, CornerPushedThroughTheOppositeFaceIsNonPositive) {
  // Corner 6 = (1,1,1) moved to (1/2, 1/2, −1/2), below the bottom face. At corner 6 the columns
  // are a = P6 − P7 = (1/2, −1/2, −3/2), b = P6 − P5 = (−1/2, 1/2, −3/2), c = P6 − P2 =
  // (−1/2, −1/2, −1/2): det = −3/2, |a| = |b| = √(11/4), |c| = √3/2, so
  // q = −(3/2) / ((11/4)(√3/2)) = −4√3/11. (Corner 2 gives −1/√3 ≈ −0.577, the others more.)
  Corners p = box();
  p[6] = Vec3d(0.5, 0.5, -0.5);
  EXPECT_NEAR(hex::scaledJacobian(p), -4 * std::sqrt(3.0) / 11, kTol);
  EXPECT_NEAR(hex::minCornerJacobian(p), -1.5, kTol);

  mesh::HexMesh m;
  m.positions.assign(p.begin(), p.end());
  m.hexes.push_back({0, 1, 2, 3, 4, 5, 6, 7});
  const hex::HexQuality q = hex::measureQuality(m);
  EXPECT_EQ(q.nonPositive, 1u);
  EXPECT_NEAR(q.minScaledJacobian, -4 * std::sqrt(3.0) / 11, kTol);
}

TEST(HexQuality, DegenerateHexIsZeroNotNaN) {
  // Corners 6 and 7 coincide: the edge between them has length 0, so corners 6 and 7 give 0 and
  // every other point is positive (e.g. corner 2: 1/√2, the centre: 48/51).
  Corners p = box();
  p[7] = p[6];
  EXPECT_EQ(hex::scaledJacobian(p), 0.0);
  EXPECT_EQ(hex::minCornerJacobian(p), 0.0);

  // Coinciding up to rounding noise is still degenerate, not an arbitrary direction.
  p[7] = p[6] + Vec3d(1e-15, -2e-15, 3e-16);
  EXPECT_EQ(hex::scaledJacobian(p), 0.0);

  // All corners in one point: no NaN from 0/0 anywhere.
  Corners point;
  point.fill(Vec3d(2, 3, 4));
  EXPECT_EQ(hex::scaledJacobian(point), 0.0);
  EXPECT_EQ(hex::minCornerJacobian(point), 0.0);

  // A hex flattened into a plane (top on bottom): every determinant is 0.
  const Corners flat = map(box(), [](const Vec3d& v) { return Vec3d(v[0], v[1], 0); });
  EXPECT_FALSE(std::isnan(hex::scaledJacobian(flat)));
  EXPECT_EQ(hex::scaledJacobian(flat), 0.0);
}

// scaledJacobian normalises each of the 12 edges once for the two corners it serves; the
// value must be the same double as normalising every corner's three columns on its own (the
// definition), on random hexes, inverted ones, and ones with a vanishing edge.
TEST(HexQuality, SharedEdgesGiveTheSameBitsAsPerCornerColumns) {
  auto reference = [](const Corners& p) {
    double longest = 0;
    for (int c = 0; c < 8; ++c)
      for (int a = 0; a < 3; ++a) {
        const Vec3d e = p[mesh::kHexCornerNeighbour[c][a]] - p[c];
        longest = std::max(longest, std::sqrt(dot(e, e)));
      }
    auto normalised = [](std::array<Vec3d, 3> cols, double zero) {
      for (Vec3d& col : cols) {
        const double len = std::sqrt(dot(col, col));
        if (!(len > zero)) return 0.0;
        col = col * (1 / len);
      }
      return std::clamp(tripleProduct(cols[0], cols[1], cols[2]), -1.0, 1.0);
    };
    std::array<Vec3d, 3> centre;
    for (int c = 0; c < 8; ++c)
      for (int a = 0; a < 3; ++a)
        if (mesh::kHexCornerOffsets[c][a] == 0)
          centre[a] += p[mesh::kHexCornerNeighbour[c][a]] - p[c];
    double q = normalised(centre, 4e-12 * longest);
    for (int c = 0; c < 8; ++c) {
      std::array<Vec3d, 3> cols;
      for (int a = 0; a < 3; ++a) {
        const Vec3d e = p[mesh::kHexCornerNeighbour[c][a]] - p[c];
        cols[a] = mesh::kHexCornerOffsets[c][a] == 0 ? e : -e;
      }
      q = std::min(q, normalised(cols, 1e-12 * longest));
    }
    return q;
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.7, 0.7);
  for (int trial = 0; trial < 20000; ++trial) {
    Corners p = box(1, 2, 0.5);
    for (Vec3d& v : p) v += Vec3d(jitter(rng), jitter(rng), jitter(rng));
    if (trial % 5 == 0) p[6] = p[5] + Vec3d(1e-15, 0, 0);
    const double want = reference(p);
    ASSERT_EQ(hex::scaledJacobian(p), want) << trial;
  }
}

/// Two unit cubes side by side along x (shared face at x = 1), the top edge at x = 2 moved out to
/// x = 2.5 (tapering the second cube), plus two hexes on the first cube's vertices: one with top
/// and bottom swapped (inverted) and one with corner 7 repeated as corner 6 (degenerate).
mesh::HexMesh smallMesh() {
  mesh::HexMesh m;
  // Vertex (i, j, k) with i ∈ {0,1,2}, j, k ∈ {0,1} has index i + 3j + 6k.
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) m.positions.emplace_back(i, j, k);
  m.positions[2 + 6][0] = m.positions[2 + 3 + 6][0] = 2.5;
  m.hexes.push_back({0, 1, 4, 3, 6, 7, 10, 9});   // unit cube: 1
  m.hexes.push_back({1, 2, 5, 4, 7, 8, 11, 10});  // tapered: 2/√5 (TaperedHex… above)
  m.hexes.push_back({6, 7, 10, 9, 0, 1, 4, 3});   // inverted: −1
  m.hexes.push_back({0, 1, 4, 3, 6, 7, 10, 10});  // degenerate: 0
  return m;
}

TEST(HexQuality, MeasureQualityOverASmallMesh) {
  const hex::HexQuality q = hex::measureQuality(smallMesh());
  ASSERT_EQ(q.scaledJacobian.size(), 4u);
  EXPECT_EQ(q.scaledJacobian[0], 1.0);
  EXPECT_NEAR(q.scaledJacobian[1], 2 / std::sqrt(5.0), kTol);
  EXPECT_EQ(q.scaledJacobian[2], -1.0);
  EXPECT_EQ(q.scaledJacobian[3], 0.0);
  EXPECT_EQ(q.minScaledJacobian, -1.0);
  EXPECT_NEAR(q.meanScaledJacobian, (1 + 2 / std::sqrt(5.0) - 1 + 0) / 4, kTol);
  EXPECT_EQ(q.nonPositive, 2u);  // the inverted and the degenerate hex
  EXPECT_EQ(q.below(-1.0), 0u);  // strictly below
  EXPECT_EQ(q.below(0.0), 1u);
  EXPECT_EQ(q.below(0.5), 2u);
  EXPECT_EQ(q.below(0.9), 3u);  // 2/√5 ≈ 0.894
  EXPECT_EQ(q.below(1.0), 3u);
  EXPECT_EQ(q.below(1.5), 4u);
}

TEST(HexQuality, EmptyMeshHasZeroSummary) {
  const hex::HexQuality q = hex::measureQuality(mesh::HexMesh{});
  EXPECT_TRUE(q.scaledJacobian.empty());
  EXPECT_EQ(q.minScaledJacobian, 0.0);
  EXPECT_EQ(q.meanScaledJacobian, 0.0);
  EXPECT_EQ(q.nonPositive, 0u);
  EXPECT_EQ(q.below(1.0), 0u);
}

TEST(HexQuality, OutOfRangeVertexIsRejected) {
  mesh::HexMesh m = smallMesh();
  m.hexes[1][5] = static_cast<mesh::HexMesh::VertexIndex>(m.numVertices());
  try {
    (void)hex::measureQuality(m);
    ADD_FAILURE() << "no error";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.code(), core::ErrorCode::kInvalidArgument) << e.what();
    EXPECT_NE(e.message().find("hex 1"), std::string::npos) << e.message();
  }
}

}  // namespace
