#pragma once
// Small synthetic seamless maps and look-up helpers shared by the analysis and T-mesh tests.
//
// The maps here are built independently of src/generate (except where a test deliberately uses
// generate::box / generate::singularPrism): `cellUnion` Kuhn-splits any union of unit grid
// cells with the identity map, so that non-box domains (an L shape) can be made. Everything is
// looked up by object position (exact for grid maps) so that tests never depend on id order.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "flexhex/core/octahedral.hpp"
#include "flexhex/core/rational.hpp"
#include "flexhex/core/transition.hpp"
#include "flexhex/mesh/seamless_map.hpp"
#include "flexhex/mesh/tet_mesh.hpp"

namespace flexhex::synthetic {

using core::EdgeId;
using core::FaceId;
using core::Rational;
using core::TetId;
using core::Transition;
using core::Vec3d;
using core::Vec3Q;
using core::VertexId;
using mesh::SeamlessMap;
using mesh::TetMesh;

using GridPoint = std::array<int, 3>;

template <class T>
void sortUnique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

/// Identity seamless map (parameter = scale · object position) on the union of the unit cells
/// whose minimum corners are listed. Each cell is split into the 6 tets (0, e_a, e_a + e_b,
/// (1,1,1)) for the 6 axis permutations (a, b, c); every square side of a cell is then cut by the
/// diagonal through its own minimum and maximum corner, so neighbouring cells agree.
inline SeamlessMap cellUnion(const std::vector<GridPoint>& cells, const Rational& scale = 1) {
  std::set<std::array<int, 3>> corners;  // keyed (z, y, x) so ids run x fastest
  for (const GridPoint& c : cells)
    for (int d = 0; d < 8; ++d)
      corners.insert({c[2] + ((d >> 2) & 1), c[1] + ((d >> 1) & 1), c[0] + (d & 1)});
  std::map<std::array<int, 3>, VertexId> id;
  core::IdVector<VertexId, Vec3d> positions;
  for (const auto& k : corners)
    id[k] = positions.push_back(
        Vec3d(static_cast<double>(k[2]), static_cast<double>(k[1]), static_cast<double>(k[0])));
  auto vid = [&](const GridPoint& g) { return id.at({g[2], g[1], g[0]}); };

  constexpr std::array<std::array<int, 3>, 6> perms{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  core::IdVector<TetId, mesh::TetVertices> tets;
  std::vector<std::array<GridPoint, 4>> grid;
  for (const GridPoint& c : cells) {
    for (const auto& p : perms) {
      std::array<GridPoint, 4> g{c, c, c, c};
      for (std::size_t k = 1; k < 4; ++k) {
        g[k] = g[k - 1];
        g[k][static_cast<std::size_t>(p[k - 1])] += 1;
      }
      auto sub = [](const GridPoint& a, const GridPoint& b) {
        return core::Vec3i(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
      };
      if (core::tripleProduct(sub(g[1], g[0]), sub(g[2], g[0]), sub(g[3], g[0])) < 0)
        std::swap(g[2], g[3]);
      tets.push_back({vid(g[0]), vid(g[1]), vid(g[2]), vid(g[3])});
      grid.push_back(g);
    }
  }
  SeamlessMap map;
  map.mesh = TetMesh(std::move(positions), std::move(tets));
  for (const auto& g : grid) {
    mesh::TetParams p;
    for (std::size_t k = 0; k < 4; ++k)
      p[k] = Vec3Q(scale * g[k][0], scale * g[k][1], scale * g[k][2]);
    map.params.push_back(p);
  }
  mesh::refreshDoubleParams(map);
  map.source = "test:cell-union";
  return map;
}

/// The vertex at an exact object position, or invalid.
inline VertexId vertexAt(const TetMesh& mesh, const Vec3d& p) {
  for (VertexId v : mesh.vertices())
    if (mesh.position(v) == p) return v;
  return VertexId::invalid();
}

/// The vertex nearest to p within 1e-9 (for prisms with irrational object coordinates).
inline VertexId vertexNear(const TetMesh& mesh, const Vec3d& p) {
  for (VertexId v : mesh.vertices()) {
    const Vec3d d = mesh.position(v) - p;
    if (std::sqrt(core::dot(d, d)) < 1e-9) return v;
  }
  return VertexId::invalid();
}

inline VertexId vertexAt(const TetMesh& mesh, double x, double y, double z) {
  return vertexAt(mesh, Vec3d(x, y, z));
}

inline EdgeId edgeAt(const TetMesh& mesh, const Vec3d& a, const Vec3d& b) {
  return mesh.findEdge(vertexAt(mesh, a), vertexAt(mesh, b));
}

/// Edges whose two end positions satisfy pred (in either order).
inline std::vector<EdgeId> edgesWhere(const TetMesh& mesh,
                                      const std::function<bool(const Vec3d&, const Vec3d&)>& pred) {
  std::vector<EdgeId> out;
  for (EdgeId e : mesh.edges()) {
    const auto& ev = mesh.edgeVertices(e);
    if (pred(mesh.position(ev[0]), mesh.position(ev[1]))) out.push_back(e);
  }
  return out;
}

/// Faces whose three corner positions satisfy pred.
inline std::vector<FaceId> facesWhere(
    const TetMesh& mesh,
    const std::function<bool(const Vec3d&, const Vec3d&, const Vec3d&)>& pred) {
  std::vector<FaceId> out;
  for (FaceId f : mesh.faces()) {
    const auto& fv = mesh.faceVertices(f);
    if (pred(mesh.position(fv[0]), mesh.position(fv[1]), mesh.position(fv[2]))) out.push_back(f);
  }
  return out;
}

inline std::vector<VertexId> verticesWhere(const TetMesh& mesh,
                                           const std::function<bool(const Vec3d&)>& pred) {
  std::vector<VertexId> out;
  for (VertexId v : mesh.vertices())
    if (pred(mesh.position(v))) out.push_back(v);
  return out;
}

/// Faces in the plane x[axis] == value whose points also satisfy `region` (at the face centroid).
inline std::vector<FaceId> planeFaces(const TetMesh& mesh, int axis, double value,
                                      const std::function<bool(const Vec3d&)>& region = {}) {
  const auto a = static_cast<std::size_t>(axis);
  return facesWhere(mesh, [&](const Vec3d& p, const Vec3d& q, const Vec3d& r) {
    if (p[a] != value || q[a] != value || r[a] != value) return false;
    return !region || region((p + q + r) * (1.0 / 3.0));
  });
}

inline std::vector<FaceId> boundaryFaces(const TetMesh& mesh) {
  std::vector<FaceId> out;
  for (FaceId f : mesh.faces())
    if (mesh.isBoundary(f)) out.push_back(f);
  return out;
}

/// Sets the wall list to the boundary faces plus `extra` (sorted, unique).
inline void setWalls(SeamlessMap& map, std::vector<FaceId> extra) {
  map.walls = boundaryFaces(map.mesh);
  map.walls.insert(map.walls.end(), extra.begin(), extra.end());
  sortUnique(map.walls);
  map.hasWallSection = true;
}

/// Re-expresses tet t in another chart: every corner parameter u becomes T(u).
inline void transformTet(SeamlessMap& map, TetId t, const Transition& T) {
  map.params.update(t, [&](mesh::TetParams& q) {
    for (Vec3Q& p : q) p = T.apply(p);
  });
  mesh::refreshDoubleParams(map);
}

/// Interior local faces of t.
inline std::vector<int> interiorLocalFaces(const TetMesh& mesh, TetId t) {
  std::vector<int> out;
  for (int f = 0; f < 4; ++f)
    if (!mesh.isBoundary(mesh.tetFace(t, f))) out.push_back(f);
  return out;
}

/// "face (a, b, c)" / "edge (a, b)" as the library's messages name elements (ascending ids).
using mesh::edgeName;
using mesh::faceName;

/// The rotation with matrix rows m (u' = m·u).
inline core::Rotation rotationOf(const core::IntMatrix3& m) {
  const auto r = core::Rotation::fromMatrix(m);
  EXPECT_TRUE(r.has_value());
  return r.value_or(core::Rotation::identity());
}

/// A rotation with no fixed axis (the 3-cycle u → v → w → u) and an odd translation: a generic
/// octahedral transition.
inline Transition genericTransition() {
  return Transition(rotationOf({{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}}),
                    Vec3Q(Rational(3), Rational(-1, 2), Rational(7)));
}

}  // namespace flexhex::synthetic
