// Dihedral angles: the double fast path must step aside (exact normals) where rounding the
// parameters would lose the angle, and agree with the exact value where it is used.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flexhex/analysis/singularities.hpp"
#include "flexhex/core/rational.hpp"
#include "flexhex/mesh/seamless_map.hpp"

namespace {

using namespace flexhex;
using core::Rational;
using core::Vec3d;
using core::Vec3Q;

/// One tet: object space the unit corner tet, parameters o + scale·{0, (1,1,0), (−1,1,0),
/// (1,0,1)} with o = offset + (1/3, 1/7, 1/11). Its dihedral angle at edge 0–1 is the angle
/// between the normals (0,0,1) and (1,−1,−1), acos(−1/√3), for any offset and positive scale;
/// no two corners share more than one coordinate, so rounding them skews the tet.
mesh::SeamlessMap cornerTet(const Rational& offset, const Rational& scale) {
  core::IdVector<core::VertexId, Vec3d> positions;
  positions.push_back(Vec3d(0, 0, 0));
  positions.push_back(Vec3d(1, 0, 0));
  positions.push_back(Vec3d(0, 1, 0));
  positions.push_back(Vec3d(0, 0, 1));
  core::IdVector<core::TetId, mesh::TetVertices> tets;
  tets.push_back({core::VertexId(0), core::VertexId(1), core::VertexId(2), core::VertexId(3)});
  mesh::SeamlessMap map;
  map.mesh = mesh::TetMesh(std::move(positions), std::move(tets));
  const Vec3Q o(offset + Rational(1, 3), offset + Rational(1, 7), offset + Rational(1, 11));
  map.params.push_back(
      {o, o + Vec3Q(scale, scale, 0), o + Vec3Q(-scale, scale, 0), o + Vec3Q(scale, 0, scale)});
  mesh::refreshDoubleParams(map);
  return map;
}

/// The same angle computed naively from the rounded parameters (what the filter protects).
double naiveQuarterTurns(const mesh::SeamlessMap& map) {
  const auto& p = map.paramsD[core::TetId(0)];
  const Vec3d e = p[1] - p[0];
  const Vec3d c = core::cross(e, Vec3d(p[2] - p[0]));
  const Vec3d d = core::cross(e, Vec3d(p[3] - p[0]));
  const Vec3d x = core::cross(c, d);
  return std::atan2(std::sqrt(core::dot(x, x)), core::dot(c, d)) / (std::numbers::pi / 2);
}

const double kExpected = std::acos(-1 / std::sqrt(3.0)) / (std::numbers::pi / 2);

double quarterTurnsAtEdge01(const mesh::SeamlessMap& map) {
  const core::EdgeId e = map.mesh.findEdge(core::VertexId(0), core::VertexId(1));
  return analysis::dihedralQuarterTurns(map, core::TetId(0), e);
}

TEST(DihedralFilter, WellShapedTetTakesTheDoublesAndIsAccurate) {
  const mesh::SeamlessMap map = cornerTet(Rational(7, 3), Rational(1, 2));
  EXPECT_NEAR(quarterTurnsAtEdge01(map), kExpected, 1e-12);
  EXPECT_NEAR(naiveQuarterTurns(map), kExpected, 1e-12);  // doubles are fine here
}

TEST(DihedralFilter, TinyTetFarFromTheOriginFallsBackToExactNormals) {
  // Corners ~1e6 away from the origin but ~1.7e-10 across: rounding each corner to a double
  // (spacing ~1e-10 there) moves it by up to half the tet, and the naive angle is wrong.
  const mesh::SeamlessMap map = cornerTet(Rational(1000000), Rational(1, 6000000000));
  ASSERT_GT(std::abs(naiveQuarterTurns(map) - kExpected), 1e-6)
      << "the case does not test the filter";
  EXPECT_NEAR(quarterTurnsAtEdge01(map), kExpected, 1e-12);
}

TEST(DihedralFilter, StaleOrMissingDoubleMirrorUsesExactNormals) {
  mesh::SeamlessMap map = cornerTet(Rational(0), Rational(1));
  map.paramsD.clear();  // no mirror: only the exact parameters can be used
  EXPECT_NEAR(quarterTurnsAtEdge01(map), kExpected, 1e-12);
}

}  // namespace
