// Two-sided distance between a hex mesh's boundary and an input triangle surface
// (hex/surface_distance.hpp), on generated boxes whose exact distances are known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "flexhex/hex/quality.hpp"
#include "flexhex/hex/surface_distance.hpp"
#include "flexhex/hex/surface_fit.hpp"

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
  // ... on one of the four boundary quads around it.
  EXPECT_NE(std::find(out.worstOutputQuad.begin(), out.worstOutputQuad.end(), top),
            out.worstOutputQuad.end());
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

/// The unit cube's surface with its top face replaced by a low pyramid with apex `apex`
/// (a convex input vertex that no hex vertex of a grid sits on).
std::vector<Triangle> cubeWithBump(const Vec3d& apex) {
  std::vector<Triangle> t;
  for (const Triangle& x : hex::boundaryTriangles(cubeTets()))
    if (!(x[0][2] == 1 && x[1][2] == 1 && x[2][2] == 1)) t.push_back(x);
  const Vec3d c[4] = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (int k = 0; k < 4; ++k) t.push_back({c[k], c[(k + 1) % 4], apex});
  return t;
}

hex::PlacedHexMesh placedGrid(int n) {
  hex::PlacedHexMesh p;
  p.mesh = gridHexes(n);
  p.constraint.assign(p.mesh.numVertices(), hex::VertexConstraint::kFree);
  for (const hex::Quad& q : hex::boundaryQuads(p.mesh))
    for (auto v : q) p.constraint[v] = hex::VertexConstraint::kSurface;
  return p;
}

TEST(SurfaceFit, PullsTheNearestSurfaceVertexOntoAConvexInputVertexTheMeshMisses) {
  const Vec3d apex(0.55, 0.5, 1.05);
  const std::vector<Triangle> input = cubeWithBump(apex);
  hex::PlacedHexMesh p = placedGrid(4);
  const double before = hex::measureSurfaceDistance(p.mesh, input).inToOut.max;
  EXPECT_NEAR(before, 0.05, 1e-9);  // the apex, 0.05 above the grid's top face
  const hex::SurfaceFitReport r = hex::fitSurface(p, input);
  EXPECT_EQ(r.candidates, 1u);
  ASSERT_EQ(r.moved, 1u);
  const std::size_t top = 2 + 5 * (2 + 5 * 4);  // (0.5, 0.5, 1), the nearest to the apex
  EXPECT_EQ(r.movedVertices, std::vector<mesh::HexMesh::VertexIndex>{static_cast<unsigned>(top)});
  EXPECT_EQ(p.mesh.positions[top], apex);
  // What remains is the pyramid's slope against the grid's flat top, not the apex.
  const hex::SurfaceDistance after = hex::measureSurfaceDistance(p.mesh, input);
  EXPECT_LT(after.hausdorff(), 0.6 * before);
  EXPECT_FALSE(after.inToOut.worst == apex);
  EXPECT_GT(hex::measureQuality(p.mesh).minScaledJacobian, 0.5);
}

TEST(SurfaceFit, LeavesAMeshThatReproducesTheSurfaceAlone) {
  hex::PlacedHexMesh p = placedGrid(3);
  const std::vector<Vec3d> positions = p.mesh.positions;
  const hex::SurfaceFitReport r = hex::fitSurface(p, hex::boundaryTriangles(cubeTets()));
  EXPECT_EQ(r.candidates, 0u);
  EXPECT_EQ(r.moved, 0u);
  EXPECT_EQ(p.mesh.positions, positions);
}

TEST(SurfaceFit, MovesNoFeatureVertexAndNoVertexOutOfReach) {
  const Vec3d apex(0.55, 0.5, 1.05);
  hex::PlacedHexMesh curves = placedGrid(4);
  for (auto& c : curves.constraint)
    if (c == hex::VertexConstraint::kSurface) c = hex::VertexConstraint::kFeatureCurve;
  hex::SurfaceFitReport r = hex::fitSurface(curves, cubeWithBump(apex));
  EXPECT_EQ(r.candidates, 1u);
  EXPECT_EQ(r.moved, 0u);
  // A bump far above the grid: no vertex within one edge length of it.
  hex::PlacedHexMesh far = placedGrid(4);
  r = hex::fitSurface(far, cubeWithBump(Vec3d(0.55, 0.5, 1.6)));
  EXPECT_EQ(r.candidates, 1u);
  EXPECT_EQ(r.moved, 0u);
}

TEST(SurfaceFit, RefusesAMoveThatWouldInvertAHexOrDropItBelowTheFloor) {
  // A deep dent: pulling the top-centre vertex (0.5, 0.5, 1) to z = 0.6, below the interior
  // vertex under it (z = 0.75), would invert the hexes there (reach widened to allow it).
  hex::PlacedHexMesh p = placedGrid(4);
  const std::vector<Vec3d> positions = p.mesh.positions;
  hex::SurfaceFitReport r =
      hex::fitSurface(p, cubeWithBump(Vec3d(0.5, 0.5, 0.6)), {.searchRadius = 2.0});
  EXPECT_EQ(r.candidates, 1u);
  EXPECT_EQ(r.moved, 0u);
  EXPECT_GE(r.rejected, 1u);
  EXPECT_EQ(p.mesh.positions, positions);
  // A shallow dent is taken at the default floor and refused at a floor of 0.99 (the hexes
  // below the moved vertex are no longer cubes).
  const std::vector<Triangle> shallow = cubeWithBump(Vec3d(0.5, 0.5, 0.85));
  r = hex::fitSurface(p, shallow, {.minScaledJacobian = 0.99});
  EXPECT_EQ(r.moved, 0u);
  EXPECT_EQ(r.rejected, 1u);
  EXPECT_EQ(p.mesh.positions, positions);
  r = hex::fitSurface(p, shallow);
  EXPECT_EQ(r.moved, 1u);
  EXPECT_GT(hex::measureQuality(p.mesh).minScaledJacobian, 0);
}

}  // namespace
