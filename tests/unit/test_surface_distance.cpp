// Two-sided distance between a hex mesh's boundary and an input triangle surface
// (hex/surface_distance.hpp), on generated boxes whose exact distances are known.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "flexhex/hex/surface_distance.hpp"

namespace {

using namespace flexhex;
using core::Vec3d;
using hex::Triangle;

/// n × n × n hexes filling [0,sx]×[0,sy]×[0,sz], vertex (i,j,k) at index i + (n+1)(j + (n+1)k).
mesh::HexMesh gridHexes(int n, double sx = 1, double sy = 1, double sz = 1) {
  mesh::HexMesh m;
  const auto id = [n](int i, int j, int k) {
    return static_cast<mesh::HexMesh::VertexIndex>(i + (n + 1) * (j + (n + 1) * k));
  };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.positions.emplace_back(sx * i / n, sy * j / n, sz * k / n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        mesh::HexMesh::Hex h;
        for (std::size_t c = 0; c < 8; ++c) {
          const auto& o = mesh::kHexCornerOffsets[c];
          h[c] = id(i + o[0], j + o[1], k + o[2]);
        }
        m.hexes.push_back(h);
      }
  return m;
}

/// The unit cube cut into Kuhn's 6 tets (all around the diagonal (0,0,0)–(1,1,1)),
/// positively oriented.
mesh::TetMesh cubeTets(double sx = 1, double sy = 1, double sz = 1) {
  core::IdVector<core::VertexId, Vec3d> positions;
  for (int c = 0; c < 8; ++c)
    positions.push_back(Vec3d(sx * (c & 1), sy * ((c >> 1) & 1), sz * ((c >> 2) & 1)));
  core::IdVector<core::TetId, mesh::TetVertices> tets;
  const int paths[6][2] = {{1, 3}, {1, 5}, {2, 3}, {2, 6}, {4, 5}, {4, 6}};
  for (const auto& p : paths) {
    mesh::TetVertices t{core::VertexId(0), core::VertexId(static_cast<std::uint32_t>(p[0])),
                        core::VertexId(static_cast<std::uint32_t>(p[1])), core::VertexId(7)};
    const Vec3d a = positions[t[1]] - positions[t[0]], b = positions[t[2]] - positions[t[0]],
                c = positions[t[3]] - positions[t[0]];
    if (core::tripleProduct(a, b, c) < 0) std::swap(t[1], t[2]);
    tets.push_back(t);
  }
  return mesh::TetMesh(std::move(positions), std::move(tets));
}

TEST(SurfaceDistance, BoundaryQuadsOfAGridAreItsOuterFacesOrientedOutward) {
  const mesh::HexMesh m = gridHexes(3);
  const std::vector<hex::Quad> quads = hex::boundaryQuads(m);
  ASSERT_EQ(quads.size(), 6u * 9u);
  for (const hex::Quad& q : quads) {
    const Vec3d& a = m.positions[q[0]];
    const Vec3d& b = m.positions[q[1]];
    const Vec3d& c = m.positions[q[2]];
    const Vec3d& d = m.positions[q[3]];
    const Vec3d centre = (a + b + c + d) * 0.25;
    const Vec3d normal = core::cross(c - a, d - b);
    EXPECT_GT(core::dot(normal, centre - Vec3d(0.5, 0.5, 0.5)), 0);
  }
  EXPECT_TRUE(hex::boundaryQuads(mesh::HexMesh{}).empty());
}

TEST(SurfaceDistance, BoundaryTrianglesOfACube) {
  const std::vector<Triangle> t = hex::boundaryTriangles(cubeTets());
  ASSERT_EQ(t.size(), 12u);
  double area = 0;
  for (const Triangle& x : t)
    area += 0.5 * std::sqrt(core::dot(core::cross(x[1] - x[0], x[2] - x[0]),
                                      core::cross(x[1] - x[0], x[2] - x[0])));
  EXPECT_NEAR(area, 6.0, 1e-12);
}

TEST(SurfaceDistance, ZeroWhereTheMeshReproducesThePlanarSurface) {
  for (int n : {1, 4}) {
    const hex::SurfaceDistance d = hex::measureSurfaceDistance(
        gridHexes(n, 2, 1, 0.5), hex::boundaryTriangles(cubeTets(2, 1, 0.5)));
    EXPECT_NEAR(d.diagonal, std::sqrt(4 + 1 + 0.25), 1e-12);
    EXPECT_LT(d.inToOut.max, 1e-12);
    EXPECT_LT(d.outToIn.max, 1e-12);
    EXPECT_LT(d.hausdorff(), 1e-12);
    EXPECT_EQ(d.outputQuads, static_cast<std::size_t>(6 * n * n));
    EXPECT_EQ(d.inputTriangles, 12u);
    EXPECT_GT(d.inToOut.samples, 12u * 7u);  // at least corners, midpoints and centre
    EXPECT_GT(d.outToIn.samples, d.outputQuads * 9);
  }
}

TEST(SurfaceDistance, ADisplacedBoundaryVertexRaisesIt) {
  const std::vector<Triangle> cube = hex::boundaryTriangles(cubeTets());
  mesh::HexMesh m = gridHexes(4);
  // Vertex (2, 2, 4): the centre of the top face.
  const std::size_t top = 2 + 5 * (2 + 5 * 4);
  ASSERT_EQ(m.positions[top], Vec3d(0.5, 0.5, 1));
  m.positions[top] = Vec3d(0.5, 0.5, 1.1);  // outward
  hex::SurfaceDistance out = hex::measureSurfaceDistance(m, cube);
  // The displaced vertex is a quad corner, a sample: 0.1 above the top face.
  EXPECT_NEAR(out.outToIn.max, 0.1, 1e-12);
  EXPECT_NEAR(out.outToIn.worst[2], 1.1, 1e-12);
  // The input's top face below the tent is off the mesh too, by less than 0.1.
  EXPECT_GT(out.inToOut.max, 0.01);
  EXPECT_LT(out.inToOut.max, 0.1);
  EXPECT_NEAR(out.relative(out.hausdorff()), 0.1 / std::sqrt(3.0), 1e-12);
  EXPECT_GT(out.outToIn.mean, 0);
  EXPECT_LT(out.outToIn.mean, 0.01);

  m.positions[top] = Vec3d(0.5, 0.5, 0.9);  // inward: the input's top face is not reached
  const hex::SurfaceDistance in = hex::measureSurfaceDistance(m, cube);
  EXPECT_NEAR(in.outToIn.max, 0.1, 1e-12);
  EXPECT_NEAR(in.inToOut.worst[2], 1, 1e-12);
  EXPECT_GT(in.inToOut.max, 0.05);
  EXPECT_LE(in.inToOut.max, 0.1 + 1e-12);
}

TEST(SurfaceDistance, AMeshThatStopsShortOfTheSurfaceIsThatFarInBothDirections) {
  // Hexes fill [0,1]² × [0, 0.9] of the unit cube: the input's top face is 0.1 from the mesh.
  const hex::SurfaceDistance d =
      hex::measureSurfaceDistance(gridHexes(3, 1, 1, 0.9), hex::boundaryTriangles(cubeTets()));
  EXPECT_NEAR(d.inToOut.max, 0.1, 1e-12);
  EXPECT_NEAR(d.outToIn.max, 0.1, 1e-12);
  // Area-weighted mean from the input side: the top face (area 1 of 6) is 0.1 away, the
  // side faces' strips above z = 0.9 add 4 · ∫(z − 0.9) dz = 0.02; (0.1 + 0.02) / 6 = 0.02.
  EXPECT_NEAR(d.inToOut.mean, 0.02, 3e-3);
  EXPECT_GT(d.mean(), 0);
  EXPECT_LT(d.mean(), d.hausdorff());
}

TEST(SurfaceDistance, EmptySurfacesGiveZero) {
  const hex::SurfaceDistance a =
      hex::measureSurfaceDistance(mesh::HexMesh{}, hex::boundaryTriangles(cubeTets()));
  EXPECT_EQ(a.hausdorff(), 0);
  EXPECT_EQ(a.inToOut.samples + a.outToIn.samples, 0u);
  const hex::SurfaceDistance b = hex::measureSurfaceDistance(gridHexes(2), {});
  EXPECT_EQ(b.hausdorff(), 0);
  EXPECT_EQ(b.relative(1), 0);
}

}  // namespace
