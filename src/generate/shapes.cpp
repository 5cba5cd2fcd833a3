// Analytic seamless maps: Kuhn-split grids in one chart (box) or k sector charts (prism).
#include "flexhex/generate/shapes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

#include "assembly.hpp"
#include "flexhex/core/error.hpp"

namespace flexhex::generate {
namespace {

using namespace detail;
using core::Error;
using core::ErrorCode;
using core::Rational;
using core::TetId;
using core::Vec3d;
using core::Vec3Q;
using core::VertexId;
using mesh::SeamlessMap;

// ---- box --------------------------------------------------------------------------------

std::vector<long long> checkedPlanes(const std::vector<int>& planes, int n, char axis) {
  std::vector<long long> out;
  for (int c : planes) {
    requireArgument(c > 0 && c < n, std::string("wall plane ") + axis + " = " + std::to_string(c) +
                                        " is not strictly inside (0, " + std::to_string(n) + ")");
    out.push_back(c);
  }
  sortUnique(out);
  return out;
}

}  // namespace

SeamlessMap box(const BoxOptions& o) {
  requireArgument(o.nx >= 1 && o.ny >= 1 && o.nz >= 1,
                  "box size " + std::to_string(o.nx) + "x" + std::to_string(o.ny) + "x" +
                      std::to_string(o.nz) + " must be at least 1 in every direction");
  requireArgument(sgn(o.scale) > 0, "box scale " + core::toString(o.scale) + " must be positive");
  requireArgument(
      o.withWalls || (o.wallPlanesU.empty() && o.wallPlanesV.empty() && o.wallPlanesW.empty()),
      "wall planes given without withWalls");
  requireArgument(cellCount(static_cast<std::uint64_t>(o.nx), static_cast<std::uint64_t>(o.ny),
                            static_cast<std::uint64_t>(o.nz))
                      .has_value(),
                  "box is too large");
  const std::array<long long, 3> n{o.nx, o.ny, o.nz};
  const std::array<std::vector<long long>, 3> planes{checkedPlanes(o.wallPlanesU, o.nx, 'u'),
                                                     checkedPlanes(o.wallPlanesV, o.ny, 'v'),
                                                     checkedPlanes(o.wallPlanesW, o.nz, 'w')};

  auto vertexId = [&](const GridPoint& g) {
    return VertexId::fromIndex(
        static_cast<std::size_t>(g[0] + (n[0] + 1) * (g[1] + (n[1] + 1) * g[2])));
  };

  Assembly assembly;
  for (long long k = 0; k <= n[2]; ++k)
    for (long long j = 0; j <= n[1]; ++j)
      for (long long i = 0; i <= n[0]; ++i)
        assembly.positions.push_back(
            Vec3d(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k)));
  for (long long k = 0; k < n[2]; ++k) {
    for (long long j = 0; j < n[1]; ++j) {
      for (long long i = 0; i < n[0]; ++i) {
        for (const auto& axes : kAxisPermutations) {
          const TetGrid g = kuhnTet(GridPoint(i, j, k), axes);
          assembly.addTet({vertexId(g[0]), vertexId(g[1]), vertexId(g[2]), vertexId(g[3])}, g);
        }
      }
    }
  }

  SeamlessMap map = assemble(
      assembly,
      [&](const GridPoint& g) {
        return Vec3Q(o.scale * toRational(g[0]), o.scale * toRational(g[1]),
                     o.scale * toRational(g[2]));
      },
      "generated:box");

  if (o.withWalls) {
    addBoundaryFaces(map.mesh, map.walls);
    addFacesWhere(
        map.mesh, assembly.grid,
        [&](const GridPoint& a, const GridPoint& b, const GridPoint& c) {
          for (std::size_t ax = 0; ax < 3; ++ax) {
            if (a[ax] != b[ax] || a[ax] != c[ax]) continue;
            if (std::binary_search(planes[ax].begin(), planes[ax].end(), a[ax])) return true;
          }
          return false;
        },
        map.walls);
  }
  if (o.withFeatures) {
    auto isExtreme = [&](std::size_t ax, long long x) { return x == 0 || x == n[ax]; };
    addVerticesWhere(
        map.mesh, assembly.grid,
        [&](const GridPoint& g) {
          return isExtreme(0, g[0]) && isExtreme(1, g[1]) && isExtreme(2, g[2]);
        },
        map.features.vertices);
    // On a box edge: two coordinates are shared by both ends and extreme.
    addEdgesWhere(
        map.mesh, assembly.grid,
        [&](const GridPoint& a, const GridPoint& b) {
          int fixedExtreme = 0;
          for (std::size_t ax = 0; ax < 3; ++ax)
            if (a[ax] == b[ax] && isExtreme(ax, a[ax])) ++fixedExtreme;
          return fixedExtreme >= 2;
        },
        map.features.edges);
  }
  finishMarkers(map, o.withWalls, o.withFeatures);
  return map;
}

// ---- singular prism -----------------------------------------------------------------------

namespace {

/// Builds the prism at `s` grid cells per unit length; nullopt if a tet would have
/// non-positive object volume.
std::optional<SeamlessMap> buildPrism(const PrismOptions& o, long long s) {
  const long long k = o.valence;
  const long long n = o.side * s;    // grid cells across a sector side
  const long long m = o.height * s;  // grid cells along w
  const double unit = 1.0 / static_cast<double>(s);
  constexpr double kTwoPi = 2.0 * std::numbers::pi;

  Assembly assembly;
  // Canonical key of a vertex: the central axis (kind 0, w), a sector side ray shared by two
  // sectors (kind 1, ray, r, w) or a sector's interior (kind 2, sector, p, q, w). Ray j is sector
  // j's side v = 0, which is also sector j−1's side u = 0.
  std::map<std::array<long long, 5>, VertexId> ids;
  auto vertex = [&](long long sector, const GridPoint& g) {
    std::array<long long, 5> key{};
    Vec3d pos;
    const double w = static_cast<double>(g[2]) * unit;
    if (g[0] == 0 && g[1] == 0) {
      key = {0, 0, 0, 0, g[2]};
      pos = Vec3d(0.0, 0.0, w);
    } else if (g[0] == 0 || g[1] == 0) {
      const long long ray = g[1] == 0 ? sector : (sector + 1) % k;
      const long long r = g[1] == 0 ? g[0] : g[1];
      key = {1, ray, r, 0, g[2]};
      const double phi = kTwoPi * static_cast<double>(ray) / static_cast<double>(k);
      const double rr = static_cast<double>(r) * unit;
      pos = Vec3d(rr * std::cos(phi), rr * std::sin(phi), w);
    } else {
      key = {2, sector, g[0], g[1], g[2]};
      const double u = static_cast<double>(g[0]) * unit;
      const double v = static_cast<double>(g[1]) * unit;
      const double r = std::hypot(u, v);
      const double phi = kTwoPi * static_cast<double>(sector) / static_cast<double>(k) +
                         std::atan2(v, u) * 4.0 / static_cast<double>(k);
      pos = Vec3d(r * std::cos(phi), r * std::sin(phi), w);
    }
    const auto [it, inserted] = ids.try_emplace(key, VertexId());
    if (inserted) it->second = assembly.positions.push_back(pos);
    return it->second;
  };

  for (long long sector = 0; sector < k; ++sector) {
    for (long long l = 0; l < m; ++l) {
      for (long long q = 0; q < n; ++q) {
        for (long long p = 0; p < n; ++p) {
          for (const auto& axes : kAxisPermutations) {
            const TetGrid g = kuhnTet(GridPoint(p, q, l), axes);
            assembly.addTet({vertex(sector, g[0]), vertex(sector, g[1]), vertex(sector, g[2]),
                             vertex(sector, g[3])},
                            g);
          }
        }
      }
    }
  }

  const Rational step = Rational(1) / toRational(s);
  SeamlessMap map = assemble(
      assembly,
      [&](const GridPoint& g) {
        return Vec3Q(step * toRational(g[0]), step * toRational(g[1]), step * toRational(g[2]));
      },
      "generated:singular-prism-k" + std::to_string(k));
  for (TetId t : map.mesh.tets())
    if (!(map.mesh.signedVolume6(t) > 0)) return std::nullopt;

  if (o.withWalls) {
    addBoundaryFaces(map.mesh, map.walls);
    addFacesWhere(
        map.mesh, assembly.grid,
        [](const GridPoint& a, const GridPoint& b, const GridPoint& c) {
          return (a[0] == 0 && b[0] == 0 && c[0] == 0) || (a[1] == 0 && b[1] == 0 && c[1] == 0);
        },
        map.walls);
  }
  if (o.withFeatures) {
    auto isCap = [m](long long w) { return w == 0 || w == m; };
    addVerticesWhere(
        map.mesh, assembly.grid,
        [&](const GridPoint& g) { return g[0] == n && g[1] == n && isCap(g[2]); },
        map.features.vertices);
    addEdgesWhere(
        map.mesh, assembly.grid,
        [&](const GridPoint& a, const GridPoint& b) {
          const bool corner = a[0] == n && a[1] == n && b[0] == n && b[1] == n;
          const bool rim =
              a[2] == b[2] && isCap(a[2]) && ((a[0] == n && b[0] == n) || (a[1] == n && b[1] == n));
          return corner || rim;
        },
        map.features.edges);
  }
  finishMarkers(map, o.withWalls, o.withFeatures);
  return map;
}

}  // namespace

SeamlessMap singularPrism(const PrismOptions& o) {
  requireArgument(o.valence >= 3 && o.valence <= 6,
                  "prism valence " + std::to_string(o.valence) + " is not in 3..6");
  requireArgument(o.side >= 1 && o.height >= 1 && o.subdivision >= 1,
                  "prism side, height and subdivision must be at least 1");
  // Refinement stops after a few doublings: the cone map is self-similar at the axis, so if
  // refining does not help quickly it never will.
  constexpr int kMaxDoublings = 3;
  long long s = o.subdivision;
  for (int attempt = 0; attempt <= kMaxDoublings; ++attempt, s *= 2) {
    const auto sideCells = static_cast<std::uint64_t>(o.side) * static_cast<std::uint64_t>(s);
    const auto heightCells = static_cast<std::uint64_t>(o.height) * static_cast<std::uint64_t>(s);
    requireArgument(
        cellCount(static_cast<std::uint64_t>(o.valence) * sideCells, sideCells, heightCells)
            .has_value(),
        "prism is too large");
    if (std::optional<SeamlessMap> map = buildPrism(o, s)) return std::move(*map);
  }
  throw Error(ErrorCode::kInternal, "singular prism of valence " + std::to_string(o.valence) +
                                        " has inverted object tets at every tried resolution");
}

}  // namespace flexhex::generate
