#pragma once
// Internal to src/generate: Kuhn-split grid tets collected in their charts, turned into a
// SeamlessMap, with walls and features picked by predicates on the grid corners.

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flexhex/core/error.hpp"
#include "flexhex/core/rational.hpp"
#include "flexhex/mesh/seamless_map.hpp"

namespace flexhex::generate::detail {

using core::Error;
using core::ErrorCode;
using core::Rational;
using core::TetId;
using core::Vec3d;
using core::VertexId;
using mesh::SeamlessMap;

/// A corner in integer grid units of its tet's chart.
using GridPoint = core::Vec3i;
using TetGrid = std::array<GridPoint, 4>;

/// Leaves room below the invalid id value and keeps 6·cells from overflowing.
constexpr std::uint64_t kMaxTets = std::uint64_t{1} << 30;

/// The 6 Kuhn tets of the unit cube: corners 0, e_a, e_a + e_b, (1,1,1) for each permutation
/// (a, b, c) of the axes. They all contain the main diagonal from 0 to (1,1,1).
constexpr std::array<std::array<int, 3>, 6> kAxisPermutations{
    {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};

inline TetGrid kuhnTet(const GridPoint& base, const std::array<int, 3>& axes) {
  TetGrid g{base, base, base, base};
  for (std::size_t c = 1; c < 4; ++c) {
    g[c] = g[c - 1];
    g[c][static_cast<std::size_t>(axes[c - 1])] += 1;
  }
  return g;
}

inline long long gridVolume6(const TetGrid& g) {
  return core::tripleProduct(g[1] - g[0], g[2] - g[0], g[3] - g[0]);
}

inline Rational toRational(long long x) {
  return Rational(static_cast<long>(x));
}

/// Tets collected with their grid corners before the mesh is built.
struct Assembly {
  core::IdVector<VertexId, Vec3d> positions;
  core::IdVector<TetId, mesh::TetVertices> tets;
  core::IdVector<TetId, TetGrid> grid;

  /// Adds a tet, reordered to be positively oriented in its chart.
  void addTet(mesh::TetVertices vertices, TetGrid corners) {
    const long long vol = gridVolume6(corners);
    core::require(vol != 0, "Kuhn tet is degenerate");
    if (vol < 0) {
      std::swap(vertices[2], vertices[3]);
      std::swap(corners[2], corners[3]);
    }
    tets.push_back(vertices);
    grid.push_back(corners);
  }
};

/// Builds the mesh and the exact parameters (gridToParam maps a grid corner to its parameter).
/// Moves the positions and tets out of `assembly`; its grid corners stay for classification.
template <class GridToParam>
SeamlessMap assemble(Assembly& assembly, GridToParam gridToParam, std::string source) {
  SeamlessMap map;
  map.mesh = mesh::TetMesh(std::move(assembly.positions), std::move(assembly.tets));
  map.params.reserve(map.mesh.numTets());
  for (TetId t : map.mesh.tets()) {
    const TetGrid& g = assembly.grid[t];
    map.params.push_back(
        {gridToParam(g[0]), gridToParam(g[1]), gridToParam(g[2]), gridToParam(g[3])});
  }
  mesh::refreshDoubleParams(map);
  map.source = std::move(source);
  map.exactSyntax = true;
  return map;
}

template <class T>
void sortUnique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

inline void addBoundaryFaces(const mesh::TetMesh& mesh, std::vector<core::FaceId>& out) {
  for (core::FaceId f : mesh.faces())
    if (mesh.isBoundary(f)) out.push_back(f);
}

/// Faces whose three grid corners (in the chart of a tet containing them) satisfy `pred`.
template <class Pred>
void addFacesWhere(const mesh::TetMesh& mesh, const core::IdVector<TetId, TetGrid>& grid, Pred pred,
                   std::vector<core::FaceId>& out) {
  for (TetId t : mesh.tets()) {
    for (int f = 0; f < 4; ++f) {
      const auto& c = mesh::kFaceCorners[static_cast<std::size_t>(f)];
      if (pred(grid[t][c[0]], grid[t][c[1]], grid[t][c[2]])) out.push_back(mesh.tetFace(t, f));
    }
  }
}

template <class Pred>
void addEdgesWhere(const mesh::TetMesh& mesh, const core::IdVector<TetId, TetGrid>& grid, Pred pred,
                   std::vector<core::EdgeId>& out) {
  for (TetId t : mesh.tets()) {
    for (int e = 0; e < 6; ++e) {
      const auto& c = mesh::kEdgeCorners[static_cast<std::size_t>(e)];
      if (pred(grid[t][c[0]], grid[t][c[1]])) out.push_back(mesh.tetEdge(t, e));
    }
  }
}

template <class Pred>
void addVerticesWhere(const mesh::TetMesh& mesh, const core::IdVector<TetId, TetGrid>& grid,
                      Pred pred, std::vector<VertexId>& out) {
  for (TetId t : mesh.tets())
    for (std::size_t c = 0; c < 4; ++c)
      if (pred(grid[t][c])) out.push_back(mesh.tetVertices(t)[c]);
}

/// Number of cells a·b·c, or nullopt if 6 times it exceeds kMaxTets.
inline std::optional<std::uint64_t> cellCount(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  const std::uint64_t limit = kMaxTets / 6;
  if (a > limit || b > limit || c > limit) return std::nullopt;
  if (a * b > limit) return std::nullopt;
  if (a * b * c > limit) return std::nullopt;
  return a * b * c;
}

inline void requireArgument(bool ok, const std::string& what) {
  if (!ok) throw Error(ErrorCode::kInvalidArgument, what);
}

/// Completes the markers of a generated map: features get all boundary faces, walls and
/// features are sorted and unique, and the wall section is written iff either was requested.
inline void finishMarkers(SeamlessMap& map, bool withWalls, bool withFeatures) {
  if (withWalls) sortUnique(map.walls);
  if (withFeatures) {
    addBoundaryFaces(map.mesh, map.features.faces);
    sortUnique(map.features.vertices);
    sortUnique(map.features.edges);
    sortUnique(map.features.faces);
  }
  map.hasWallSection = withWalls || withFeatures;
}

}  // namespace flexhex::generate::detail
