#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>
#include <set>
#include <vector>

#include "flexhex/core/error.hpp"
#include "flexhex/core/transition.hpp"
#include "flexhex/generate/shapes.hpp"

using flexhex::core::Direction;
using flexhex::core::EdgeId;
using flexhex::core::ErrorCode;
using flexhex::core::FaceId;
using flexhex::core::Rational;
using flexhex::core::Rotation;
using flexhex::core::TetId;
using flexhex::core::Transition;
using flexhex::core::Vec3d;
using flexhex::core::Vec3Q;
using flexhex::core::VertexId;
using flexhex::generate::BoxOptions;
using flexhex::generate::PrismOptions;
using flexhex::mesh::SeamlessMap;
using flexhex::mesh::TetMesh;

namespace {

constexpr double kPi = std::numbers::pi;

/// The transition from the chart of the face's first tet to that of its second tet, found by
/// trying all 24 rotations on the shared triangle's edge vectors; nullopt if none fits exactly.
std::optional<Transition> faceTransition(const SeamlessMap& map, FaceId f) {
  const auto& hf = map.mesh.faceHalfFaces(f);
  const TetId a = TetMesh::tetOf(hf[0]);
  const TetId b = TetMesh::tetOf(hf[1]);
  const auto& v = map.mesh.faceVertices(f);
  std::array<Vec3Q, 3> pa, pb;
  for (std::size_t i = 0; i < 3; ++i) {
    pa[i] = map.param(a, v[i]);
    pb[i] = map.param(b, v[i]);
  }
  for (int r = 0; r < Rotation::kCount; ++r) {
    const Rotation rot = Rotation::fromIndex(r);
    if (rot.apply(pa[1] - pa[0]) != pb[1] - pb[0]) continue;
    if (rot.apply(pa[2] - pa[0]) != pb[2] - pb[0]) continue;
    if (rot.apply(pa[2] - pa[1]) != pb[2] - pb[1]) continue;
    const Transition t(rot, pb[0] - rot.apply(pa[0]));
    for (std::size_t i = 0; i < 3; ++i)
      if (t.apply(pa[i]) != pb[i]) return std::nullopt;
    return t;
  }
  return std::nullopt;
}

/// Transition from tet `from`'s chart to tet `to`'s chart across their shared face f.
Transition transitionBetween(const SeamlessMap& map, TetId from, FaceId f) {
  const std::optional<Transition> t = faceTransition(map, f);
  if (!t) throw std::runtime_error("face is not seamless");
  return TetMesh::tetOf(map.mesh.faceHalfFaces(f)[0]) == from ? *t : t->inverse();
}

struct SeamlessCount {
  std::size_t broken = 0;       ///< interior faces with no exact transition
  std::size_t nonIdentity = 0;  ///< interior faces with a non-identity transition
};

SeamlessCount countTransitions(const SeamlessMap& map) {
  SeamlessCount n;
  for (FaceId f : map.mesh.faces()) {
    if (map.mesh.isBoundary(f)) continue;
    const std::optional<Transition> t = faceTransition(map, f);
    if (!t) {
      ++n.broken;
    } else if (!t->isIdentity()) {
      ++n.nonIdentity;
    }
  }
  return n;
}

/// Expects exact seamlessness of every interior face; returns the number of interior faces
/// whose transition is not the identity.
std::size_t checkSeamless(const SeamlessMap& map) {
  const SeamlessCount n = countTransitions(map);
  EXPECT_EQ(n.broken, 0u) << "interior faces without an exact transition";
  return n.nonIdentity;
}

Vec3d sub(const Vec3d& a, const Vec3d& b) {
  return a - b;
}
double norm(const Vec3d& a) {
  return std::sqrt(flexhex::core::dot(a, a));
}

/// Dihedral angle of tet t at its edge (a, b), in t's own chart (double).
double parametricDihedral(const SeamlessMap& map, TetId t, VertexId a, VertexId b) {
  std::array<int, 2> other{};
  int n = 0;
  for (int c = 0; c < 4; ++c) {
    const VertexId v = map.mesh.tetVertices(t)[static_cast<std::size_t>(c)];
    if (v != a && v != b) other[static_cast<std::size_t>(n++)] = c;
  }
  const auto& p = map.paramsD[t];
  const Vec3d pa = p[static_cast<std::size_t>(map.mesh.localCorner(t, a))];
  const Vec3d pb = p[static_cast<std::size_t>(map.mesh.localCorner(t, b))];
  const Vec3d axis = sub(pb, pa) * (1.0 / norm(sub(pb, pa)));
  auto perpendicular = [&](int c) {
    const Vec3d d = sub(p[static_cast<std::size_t>(c)], pa);
    return sub(d, axis * flexhex::core::dot(d, axis));
  };
  const Vec3d x = perpendicular(other[0]);
  const Vec3d y = perpendicular(other[1]);
  return std::atan2(norm(flexhex::core::cross(x, y)), flexhex::core::dot(x, y));
}

double angleAroundEdge(const SeamlessMap& map, EdgeId e) {
  const auto& ev = map.mesh.edgeVertices(e);
  double sum = 0;
  for (TetId t : map.mesh.edgeFan(e)) sum += parametricDihedral(map, t, ev[0], ev[1]);
  return sum;
}

/// The chart of the first fan tet continued once around interior edge e and expressed in that
/// tet's original chart (the development map): identity for a regular edge, a rotation about
/// the edge by (parametric angle / 90°) quarter turns for a singular one.
Transition holonomy(const SeamlessMap& map, EdgeId e) {
  const auto fan = map.mesh.edgeFan(e);
  const auto faces = map.mesh.edgeFaces(e);
  // forward = T(t0→t1) then T(t1→t2) … then T(t_{n−1}→t0); the development map is its inverse.
  Transition forward;
  for (std::size_t i = 1; i < fan.size(); ++i)
    forward = forward.then(transitionBetween(map, fan[i - 1], faces[i]));
  forward = forward.then(transitionBetween(map, fan.back(), faces[0]));
  return forward.inverse();
}

/// Signed axis direction of an exact vector, or nullopt if it is not axis-aligned.
std::optional<Direction> directionOf(const Vec3Q& d) {
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (d[static_cast<std::size_t>(i)] != 0) {
      if (axis >= 0) return std::nullopt;
      axis = i;
    }
  }
  if (axis < 0) return std::nullopt;
  return Direction(flexhex::core::axisFromIndex(axis), d[static_cast<std::size_t>(axis)] > 0);
}

/// Connected components of tets across interior faces that are not walls.
std::size_t countBlocks(const SeamlessMap& map) {
  std::vector<std::uint32_t> parent(map.mesh.numTets());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  const std::set<FaceId> walls(map.walls.begin(), map.walls.end());
  for (FaceId f : map.mesh.faces()) {
    if (map.mesh.isBoundary(f) || walls.count(f) != 0) continue;
    const auto& hf = map.mesh.faceHalfFaces(f);
    parent[find(TetMesh::tetOf(hf[0]).index())] = find(TetMesh::tetOf(hf[1]).index());
  }
  std::size_t roots = 0;
  for (std::uint32_t i = 0; i < parent.size(); ++i) roots += find(i) == i;
  return roots;
}

std::size_t countBoundaryFaces(const TetMesh& mesh) {
  std::size_t n = 0;
  for (FaceId f : mesh.faces()) n += mesh.isBoundary(f);
  return n;
}

/// Every tet positive in both spaces; returns the exact total parametric volume.
Rational checkVolumes(const SeamlessMap& map) {
  Rational total = 0;
  for (TetId t : map.mesh.tets()) {
    const Rational v6 = flexhex::mesh::parametricVolume6(map, t);
    EXPECT_GT(v6, 0) << "tet " << t;
    EXPECT_GT(map.mesh.signedVolume6(t), 0.0) << "tet " << t;
    total += v6;
  }
  return total / 6;
}

void checkWellFormed(const SeamlessMap& map) {
  ASSERT_EQ(map.params.size(), map.mesh.numTets());
  ASSERT_EQ(map.paramsD.size(), map.mesh.numTets());
  for (TetId t : map.mesh.tets())
    for (std::size_t c = 0; c < 4; ++c)
      EXPECT_EQ(map.paramsD[t][c], flexhex::core::toDouble(map.params[t][c]));
  EXPECT_TRUE(std::is_sorted(map.walls.begin(), map.walls.end()));
  EXPECT_TRUE(std::adjacent_find(map.walls.begin(), map.walls.end()) == map.walls.end());
  const auto& fe = map.features;
  EXPECT_TRUE(std::is_sorted(fe.vertices.begin(), fe.vertices.end()));
  EXPECT_TRUE(std::adjacent_find(fe.vertices.begin(), fe.vertices.end()) == fe.vertices.end());
  EXPECT_TRUE(std::is_sorted(fe.edges.begin(), fe.edges.end()));
  EXPECT_TRUE(std::adjacent_find(fe.edges.begin(), fe.edges.end()) == fe.edges.end());
  EXPECT_TRUE(std::is_sorted(fe.faces.begin(), fe.faces.end()));
  EXPECT_TRUE(std::adjacent_find(fe.faces.begin(), fe.faces.end()) == fe.faces.end());
  EXPECT_TRUE(map.exactSyntax);
  // A ball: Euler characteristic V − E + F − T = 1.
  const TetMesh& m = map.mesh;
  EXPECT_EQ(static_cast<long long>(m.numVertices()) - static_cast<long long>(m.numEdges()) +
                static_cast<long long>(m.numFaces()) - static_cast<long long>(m.numTets()),
            1);
}

/// Boundary edges whose parametric angle is 90° (within 1e-9); every other boundary edge must
/// be flat (180°).
std::vector<EdgeId> rightAngleBoundaryEdges(const SeamlessMap& map) {
  std::vector<EdgeId> out;
  for (EdgeId e : map.mesh.edges()) {
    if (!map.mesh.isBoundary(e)) continue;
    const double angle = angleAroundEdge(map, e);
    if (std::abs(angle - kPi / 2) < 1e-9) {
      out.push_back(e);
    } else {
      EXPECT_NEAR(angle, kPi, 1e-9) << "boundary edge " << e;
    }
  }
  return out;
}

}  // namespace

// ---- box ----------------------------------------------------------------------------------

TEST(GenerateBox, CountsVolumesAndIdentityMap) {
  const std::vector<std::array<int, 3>> sizes{{1, 1, 1}, {2, 1, 1}, {3, 2, 4}};
  for (const auto& [nx, ny, nz] : sizes) {
    BoxOptions o;
    o.nx = nx;
    o.ny = ny;
    o.nz = nz;
    const SeamlessMap map = flexhex::generate::box(o);
    SCOPED_TRACE(testing::Message() << nx << "x" << ny << "x" << nz);
    checkWellFormed(map);
    EXPECT_EQ(map.mesh.numVertices(), static_cast<std::size_t>((nx + 1) * (ny + 1) * (nz + 1)));
    EXPECT_EQ(map.mesh.numTets(), static_cast<std::size_t>(6 * nx * ny * nz));
    // Each unit square of the surface is cut into two triangles.
    EXPECT_EQ(countBoundaryFaces(map.mesh),
              static_cast<std::size_t>(4 * (nx * ny + ny * nz + nx * nz)));
    EXPECT_EQ(checkVolumes(map), Rational(nx * ny * nz));
    double objectVolume = 0;
    for (TetId t : map.mesh.tets()) objectVolume += map.mesh.signedVolume6(t) / 6;
    EXPECT_NEAR(objectVolume, nx * ny * nz, 1e-12);
    // Identity map: every corner parameter is its vertex's object position.
    for (TetId t : map.mesh.tets())
      for (std::size_t c = 0; c < 4; ++c)
        EXPECT_EQ(flexhex::core::toDouble(map.params[t][c]),
                  map.mesh.position(map.mesh.tetVertices(t)[c]));
    EXPECT_EQ(checkSeamless(map), 0u);
    EXPECT_TRUE(map.walls.empty());
    EXPECT_TRUE(map.features.vertices.empty() && map.features.edges.empty() &&
                map.features.faces.empty());
    EXPECT_FALSE(map.hasWallSection);
    EXPECT_EQ(map.source, "generated:box");
  }
}

TEST(GenerateBox, ScaleMultipliesParameters) {
  BoxOptions o;
  o.nx = 2;
  o.ny = 3;
  o.nz = 1;
  o.scale = Rational(3, 2);
  const SeamlessMap map = flexhex::generate::box(o);
  checkWellFormed(map);
  EXPECT_EQ(checkVolumes(map), Rational(6) * o.scale * o.scale * o.scale);
  for (TetId t : map.mesh.tets()) {
    for (std::size_t c = 0; c < 4; ++c) {
      const Vec3d& x = map.mesh.position(map.mesh.tetVertices(t)[c]);
      const Vec3Q expected{Rational(x[0]) * o.scale, Rational(x[1]) * o.scale,
                           Rational(x[2]) * o.scale};
      EXPECT_EQ(map.params[t][c], expected);
    }
  }
  EXPECT_EQ(checkSeamless(map), 0u);
}

TEST(GenerateBox, EveryEdgeIsRegularExceptTheTwelveBoxEdges) {
  BoxOptions o;
  o.nx = 2;
  o.ny = 3;
  o.nz = 2;
  o.withFeatures = true;
  const SeamlessMap map = flexhex::generate::box(o);
  for (EdgeId e : map.mesh.edges()) {
    if (map.mesh.isBoundary(e)) continue;
    EXPECT_NEAR(angleAroundEdge(map, e), 2 * kPi, 1e-9) << "edge " << e;
    EXPECT_TRUE(holonomy(map, e).isIdentity()) << "edge " << e;
  }
  // The box edges are chains of nx, ny or nz unit tet edges, four of each; they are exactly the
  // explicit feature edges.
  const std::vector<EdgeId> sharp = rightAngleBoundaryEdges(map);
  EXPECT_EQ(sharp.size(), static_cast<std::size_t>(4 * (o.nx + o.ny + o.nz)));
  EXPECT_EQ(sharp, map.features.edges);
}

TEST(GenerateBox, WallsOnBoundaryAndPlanesGiveBlocks) {
  BoxOptions o;
  o.nx = 2;
  o.withWalls = true;
  o.wallPlanesU = {1};
  SeamlessMap map = flexhex::generate::box(o);
  checkWellFormed(map);
  EXPECT_TRUE(map.hasWallSection);
  EXPECT_EQ(countBlocks(map), 2u);
  // Boundary: 4·(2 + 1 + 2) triangles; the plane u = 1 adds 2·1·1.
  EXPECT_EQ(map.walls.size(), 20u + 2u);

  o = BoxOptions();
  o.nx = 3;
  o.ny = 3;
  o.nz = 2;
  o.withWalls = true;
  o.wallPlanesU = {2, 1, 2};  // repeats are allowed
  o.wallPlanesV = {1};
  o.wallPlanesW = {1};
  map = flexhex::generate::box(o);
  checkWellFormed(map);
  EXPECT_EQ(countBlocks(map), 3u * 2u * 2u);
  const std::size_t boundary = 4 * (9 + 6 + 6);
  const std::size_t planes = 2 * (2 * 3 * 2) + 2 * (3 * 2) + 2 * (3 * 3);
  EXPECT_EQ(map.walls.size(), boundary + planes);
  for (FaceId f : map.mesh.faces()) {
    if (map.mesh.isBoundary(f)) {
      EXPECT_TRUE(std::binary_search(map.walls.begin(), map.walls.end(), f));
    }
  }

  // No planes: one block.
  o = BoxOptions();
  o.nx = 2;
  o.ny = 2;
  o.nz = 2;
  o.withWalls = true;
  map = flexhex::generate::box(o);
  EXPECT_EQ(countBlocks(map), 1u);
  EXPECT_EQ(map.walls.size(), countBoundaryFaces(map.mesh));
}

TEST(GenerateBox, FeaturesAreCornersBoxEdgesAndBoundary) {
  BoxOptions o;
  o.nx = 3;
  o.ny = 1;
  o.nz = 2;
  o.withFeatures = true;
  const SeamlessMap map = flexhex::generate::box(o);
  checkWellFormed(map);
  EXPECT_TRUE(map.hasWallSection);
  EXPECT_TRUE(map.walls.empty());
  std::set<std::array<double, 3>> corners;
  for (VertexId v : map.features.vertices) {
    const Vec3d& p = map.mesh.position(v);
    corners.insert({p[0], p[1], p[2]});
  }
  std::set<std::array<double, 3>> expected;
  for (double x : {0.0, 3.0})
    for (double y : {0.0, 1.0})
      for (double z : {0.0, 2.0}) expected.insert({x, y, z});
  EXPECT_EQ(map.features.vertices.size(), 8u);
  EXPECT_EQ(corners, expected);
  EXPECT_EQ(map.features.edges.size(), static_cast<std::size_t>(4 * (3 + 1 + 2)));
  EXPECT_EQ(map.features.faces.size(), countBoundaryFaces(map.mesh));
  for (FaceId f : map.features.faces) EXPECT_TRUE(map.mesh.isBoundary(f));
}

TEST(GenerateBox, RejectsBadOptions) {
  auto expectInvalid = [](const BoxOptions& o) {
    try {
      (void)flexhex::generate::box(o);
      ADD_FAILURE() << "no error";
    } catch (const flexhex::core::Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument) << e.what();
    }
  };
  BoxOptions o;
  o.nx = 0;
  expectInvalid(o);
  o = BoxOptions();
  o.nz = -2;
  expectInvalid(o);
  o = BoxOptions();
  o.scale = 0;
  expectInvalid(o);
  o.scale = Rational(-1, 2);
  expectInvalid(o);
  o = BoxOptions();
  o.nx = 2;
  o.wallPlanesU = {1};  // without withWalls
  expectInvalid(o);
  o.withWalls = true;
  o.wallPlanesU = {2};  // on the boundary, not inside
  expectInvalid(o);
  o.wallPlanesU = {0};
  expectInvalid(o);
  o.wallPlanesU = {};
  o.wallPlanesV = {1};  // ny = 1: no interior plane exists
  expectInvalid(o);
  o = BoxOptions();
  o.nx = o.ny = o.nz = 100000;
  expectInvalid(o);
}

TEST(GenerateChecks, SeamlessCheckDetectsBrokenAndShiftedCharts) {
  // The checks above must be able to fail: nudge one corner parameter (breaking the faces around
  // that corner), or shift one tet's whole chart (a valid translation-only transition).
  flexhex::generate::BoxOptions o;
  o.nx = 2;
  const SeamlessMap box = flexhex::generate::box(o);
  const TetId t(5);
  SeamlessMap nudged = box;
  nudged.params.set(t, 0, 0, nudged.params.value(t, 0, 0) + Rational(1, 7));
  ASSERT_GT(flexhex::mesh::parametricVolume6(nudged, t), 0);
  std::size_t interiorFacesAtCorner = 0;
  for (int f = 0; f < 4; ++f) {
    if (f != 0 && !box.mesh.isBoundary(box.mesh.tetFace(t, f))) ++interiorFacesAtCorner;
  }
  ASSERT_GT(interiorFacesAtCorner, 0u);
  EXPECT_EQ(countTransitions(nudged).broken, interiorFacesAtCorner);

  SeamlessMap shifted = box;
  shifted.params.update(t, [](flexhex::mesh::TetParams& q) {
    for (Vec3Q& p : q) p += Vec3Q(Rational(3), Rational(-1, 2), Rational(0));
  });
  std::size_t interiorFaces = 0;
  for (int f = 0; f < 4; ++f) interiorFaces += !box.mesh.isBoundary(box.mesh.tetFace(t, f));
  const SeamlessCount n = countTransitions(shifted);
  EXPECT_EQ(n.broken, 0u);
  EXPECT_EQ(n.nonIdentity, interiorFaces);
}

// ---- singular prism -------------------------------------------------------------------------

namespace {

/// The grid resolution actually used, from the tet count 6·k·(a·s)²·(h·s).
long long usedSubdivision(const SeamlessMap& map, const PrismOptions& o) {
  const long long unit = 6LL * o.valence * o.side * o.side * o.height;
  const auto tets = static_cast<long long>(map.mesh.numTets());
  EXPECT_EQ(tets % unit, 0);
  const auto s = static_cast<long long>(std::llround(std::cbrt(static_cast<double>(tets / unit))));
  EXPECT_EQ(s * s * s * unit, tets);
  return s;
}

/// Interior edges whose two ends lie on the central axis: in every chart the axis is u = v = 0.
std::vector<EdgeId> centralEdges(const SeamlessMap& map) {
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

}  // namespace

TEST(GeneratePrism, CountsVolumesAndSeamlessness) {
  for (int k : {3, 4, 5, 6}) {
    // side, height, subdivision
    const std::vector<std::array<int, 3>> shapes{{2, 2, 1}, {1, 1, 1}, {3, 1, 1}, {1, 2, 2}};
    for (const auto& [a, h, s] : shapes) {
      PrismOptions o;
      o.valence = k;
      o.side = a;
      o.height = h;
      o.subdivision = s;
      const SeamlessMap map = flexhex::generate::singularPrism(o);
      SCOPED_TRACE(testing::Message() << "k=" << k << " a=" << a << " h=" << h << " s=" << s);
      checkWellFormed(map);
      // s = 1 and 2 are fine enough for every supported valence: no extra refinement.
      EXPECT_EQ(usedSubdivision(map, o), s);
      const long long n = a * s, m = h * s;
      // Axis, k rays shared by two sectors each, k sector interiors; on m + 1 levels.
      EXPECT_EQ(map.mesh.numVertices(),
                static_cast<std::size_t>((m + 1) * (1 + k * n + k * n * n)));
      EXPECT_EQ(checkVolumes(map), Rational(k * a * a * h));
      // Only the sector sides carry a transition: k sides of n·m squares, two triangles each.
      EXPECT_EQ(checkSeamless(map), static_cast<std::size_t>(2 * k * n * m));
      // Top and bottom (2·k·n² squares) and two outer sides per sector (2·k·n·m squares).
      EXPECT_EQ(countBoundaryFaces(map.mesh),
                static_cast<std::size_t>(2 * (2 * k * n * n + 2 * k * n * m)));
      EXPECT_FALSE(map.hasWallSection);
      EXPECT_EQ(map.source, "generated:singular-prism-k" + std::to_string(k));
    }
  }
}

TEST(GeneratePrism, SectorSideTransitionIsAQuarterTurnAboutW) {
  PrismOptions o;
  o.valence = 5;
  const SeamlessMap map = flexhex::generate::singularPrism(o);
  const Rotation quarter = Rotation::aboutAxis(Direction(flexhex::core::Axis::kW, true), 1);
  for (FaceId f : map.mesh.faces()) {
    if (map.mesh.isBoundary(f)) continue;
    const std::optional<Transition> t = faceTransition(map, f);
    ASSERT_TRUE(t.has_value());
    if (t->isIdentity()) continue;
    // The axis is fixed, so there is no translation; the turn is ±90° about w.
    EXPECT_EQ(t->translation(), Vec3Q(0, 0, 0));
    EXPECT_TRUE(t->rotation() == quarter || t->rotation() == quarter.inverse()) << t->rotation();
  }
}

TEST(GeneratePrism, CentralChainIsSingularWithAngleAndHolonomyOfKQuarterTurns) {
  for (int k : {3, 4, 5, 6}) {
    PrismOptions o;
    o.valence = k;
    o.side = 2;
    o.height = 3;
    const SeamlessMap map = flexhex::generate::singularPrism(o);
    SCOPED_TRACE(testing::Message() << "k=" << k);
    const std::vector<EdgeId> central = centralEdges(map);
    ASSERT_EQ(central.size(), 3u);  // h unit edges along the axis
    for (EdgeId e : central) {
      ASSERT_FALSE(map.mesh.isBoundary(e));
      EXPECT_NEAR(angleAroundEdge(map, e), k * kPi / 2, 1e-9);
      const TetId t0 = map.mesh.edgeFan(e).front();
      const auto& ev = map.mesh.edgeVertices(e);
      const std::optional<Direction> d = directionOf(map.param(t0, ev[1]) - map.param(t0, ev[0]));
      ASSERT_TRUE(d.has_value());
      EXPECT_EQ(d->axis(), flexhex::core::Axis::kW);
      const Transition h = holonomy(map, e);
      EXPECT_EQ(h.rotation().quarterTurnsAbout(*d), k % 4) << h;
      // The edge itself is fixed by the development map.
      EXPECT_EQ(h.apply(map.param(t0, ev[0])), map.param(t0, ev[0]));
      EXPECT_EQ(h.apply(map.param(t0, ev[1])), map.param(t0, ev[1]));
    }
    // Every other interior edge is regular.
    for (EdgeId e : map.mesh.edges()) {
      if (map.mesh.isBoundary(e) || std::find(central.begin(), central.end(), e) != central.end())
        continue;
      EXPECT_NEAR(angleAroundEdge(map, e), 2 * kPi, 1e-9) << "edge " << e;
      EXPECT_TRUE(holonomy(map, e).isIdentity()) << "edge " << e;
    }
  }
}

TEST(GeneratePrism, WallsCutOneBlockPerSector) {
  for (int k : {3, 4, 5, 6}) {
    PrismOptions o;
    o.valence = k;
    o.side = 2;
    o.height = 1;
    o.withWalls = true;
    const SeamlessMap map = flexhex::generate::singularPrism(o);
    SCOPED_TRACE(testing::Message() << "k=" << k);
    checkWellFormed(map);
    EXPECT_TRUE(map.hasWallSection);
    EXPECT_EQ(countBlocks(map), static_cast<std::size_t>(k));
    // Boundary plus the k sector sides (2·a·h triangles each).
    EXPECT_EQ(map.walls.size(),
              countBoundaryFaces(map.mesh) + static_cast<std::size_t>(2 * k * 2 * 1));
    // The interior walls are exactly the faces with a non-identity transition.
    for (FaceId f : map.mesh.faces()) {
      if (map.mesh.isBoundary(f)) continue;
      const bool isWall = std::binary_search(map.walls.begin(), map.walls.end(), f);
      EXPECT_EQ(isWall, !faceTransition(map, f).value().isIdentity()) << "face " << f;
    }
  }
}

TEST(GeneratePrism, FeaturesAreTheRightAngleBoundaryEdges) {
  for (int k : {3, 5}) {
    PrismOptions o;
    o.valence = k;
    o.side = 2;
    o.height = 3;
    o.withFeatures = true;
    const SeamlessMap map = flexhex::generate::singularPrism(o);
    SCOPED_TRACE(testing::Message() << "k=" << k);
    checkWellFormed(map);
    EXPECT_TRUE(map.walls.empty());
    EXPECT_TRUE(map.hasWallSection);
    // k vertical corner edges of h unit edges, 2k sides of a unit edges on each of top/bottom.
    EXPECT_EQ(map.features.edges.size(), static_cast<std::size_t>(k * 3 + 2 * 2 * k * 2));
    EXPECT_EQ(map.features.edges, rightAngleBoundaryEdges(map));
    EXPECT_EQ(map.features.faces.size(), countBoundaryFaces(map.mesh));
    // The feature vertices are where three feature edges meet.
    std::vector<VertexId> threeWay;
    for (VertexId v : map.mesh.vertices()) {
      int count = 0;
      for (EdgeId e : map.mesh.vertexEdges(v))
        count += std::binary_search(map.features.edges.begin(), map.features.edges.end(), e);
      EXPECT_TRUE(count == 0 || count == 2 || count == 3) << "vertex " << v;
      if (count == 3) threeWay.push_back(v);
    }
    EXPECT_EQ(threeWay.size(), static_cast<std::size_t>(2 * k));
    EXPECT_EQ(map.features.vertices, threeWay);
    // They sit at the outer corners: radius a·√2, on the bottom or top.
    for (VertexId v : map.features.vertices) {
      const Vec3d& p = map.mesh.position(v);
      EXPECT_NEAR(std::hypot(p[0], p[1]), 2 * std::sqrt(2.0), 1e-12);
      EXPECT_TRUE(p[2] == 0.0 || p[2] == 3.0);
    }
  }
}

TEST(GeneratePrism, ObjectSectorsTileAFullTurn) {
  for (int k : {3, 4, 5, 6}) {
    PrismOptions o;
    o.valence = k;
    o.side = 1;
    o.height = 1;
    const SeamlessMap map = flexhex::generate::singularPrism(o);
    // Vertices on the level w = 0 at radius 1 (the sector-side rays) are k points 2π/k apart.
    std::vector<double> angles;
    for (VertexId v : map.mesh.vertices()) {
      const Vec3d& p = map.mesh.position(v);
      if (p[2] == 0.0 && std::abs(std::hypot(p[0], p[1]) - 1.0) < 1e-12)
        angles.push_back(std::atan2(p[1], p[0]));
    }
    ASSERT_EQ(angles.size(), static_cast<std::size_t>(k));
    std::sort(angles.begin(), angles.end());
    for (std::size_t i = 1; i < angles.size(); ++i)
      EXPECT_NEAR(angles[i] - angles[i - 1], 2 * kPi / k, 1e-12);
    // Every vertex lies within radius √2 (the sector corner), so the tets, all positive, fill
    // less than that cylinder; for k = 4 the sectors are exact quadrants of the square
    // [−1, 1]² and the volume is 4.
    double volume = 0;
    for (TetId t : map.mesh.tets()) volume += map.mesh.signedVolume6(t) / 6;
    EXPECT_GT(volume, 0.0);
    EXPECT_LT(volume, kPi * 2.0);
    if (k == 4) {
      EXPECT_NEAR(volume, 4.0, 1e-12);
    }
  }
}

TEST(GeneratePrism, RejectsBadOptions) {
  auto expectInvalid = [](const PrismOptions& o) {
    try {
      (void)flexhex::generate::singularPrism(o);
      ADD_FAILURE() << "no error";
    } catch (const flexhex::core::Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument) << e.what();
    }
  };
  PrismOptions o;
  o.valence = 2;
  expectInvalid(o);
  o.valence = 7;
  expectInvalid(o);
  o = PrismOptions();
  o.side = 0;
  expectInvalid(o);
  o = PrismOptions();
  o.height = 0;
  expectInvalid(o);
  o = PrismOptions();
  o.subdivision = 0;
  expectInvalid(o);
  o = PrismOptions();
  o.side = 100000;
  expectInvalid(o);
}
