// Seamless maps extruded from planar quad layouts (one chart per quad × [0, h]).
#include "flexhex/generate/quad_layout.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "assembly.hpp"
#include "flexhex/core/error.hpp"

namespace flexhex::generate {
namespace {

using namespace detail;
using core::Vec3d;
using core::Vec3Q;

using Point2 = std::array<double, 2>;

double cross(const Point2& a, const Point2& b, const Point2& c) {
  return (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
}

/// Per layout point: how many quads meet it and whether it lies on a boundary edge.
struct PointUse {
  int quads = 0;
  bool boundary = false;
};

struct LayoutUse {
  std::vector<PointUse> points;
  std::set<std::pair<int, int>> boundaryEdges;  ///< (lo, hi) used by one quad only
};

LayoutUse checkLayout(const QuadLayout& layout) {
  const int np = static_cast<int>(layout.points.size());
  requireArgument(!layout.quads.empty(), "quad layout has no quads");
  for (const Point2& p : layout.points)
    requireArgument(std::isfinite(p[0]) && std::isfinite(p[1]),
                    "quad layout has a point that is not finite");
  std::map<std::pair<int, int>, std::array<int, 2>> edgeUses;  // (lo, hi) → uses lo→hi, hi→lo
  LayoutUse result;
  std::vector<PointUse>& uses = result.points;
  uses.resize(static_cast<std::size_t>(np));
  for (std::size_t qi = 0; qi < layout.quads.size(); ++qi) {
    const auto& q = layout.quads[qi];
    const std::string name = "quad " + std::to_string(qi);
    for (int i = 0; i < 4; ++i) {
      requireArgument(q[static_cast<std::size_t>(i)] >= 0 && q[static_cast<std::size_t>(i)] < np,
                      name + " names a missing point");
    }
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = i + 1; j < 4; ++j)
        requireArgument(q[i] != q[j], name + " repeats a point");
    for (std::size_t i = 0; i < 4; ++i) {
      const auto& a = layout.points[static_cast<std::size_t>(q[i])];
      const auto& b = layout.points[static_cast<std::size_t>(q[(i + 1) % 4])];
      const auto& c = layout.points[static_cast<std::size_t>(q[(i + 2) % 4])];
      requireArgument(cross(a, b, c) > 0, name + " is not strictly convex and counter-clockwise");
      const int from = q[i];
      const int to = q[(i + 1) % 4];
      auto& use = edgeUses[{std::min(from, to), std::max(from, to)}];
      ++use[from < to ? 0 : 1];
      requireArgument(use[0] <= 1 && use[1] <= 1,
                      name + " uses an edge that another quad uses in the same direction");
      ++uses[static_cast<std::size_t>(q[i])].quads;
    }
  }
  for (const auto& [edge, use] : edgeUses) {
    if (use[0] + use[1] == 1) {
      uses[static_cast<std::size_t>(edge.first)].boundary = true;
      uses[static_cast<std::size_t>(edge.second)].boundary = true;
      result.boundaryEdges.insert(edge);
    }
  }
  return result;
}

/// Which layout element a chart grid point (p, q) of a quad with n cells per side lies on.
struct LayoutPlace {
  enum Kind { kPoint, kEdge, kInside } kind = kInside;
  int a = -1, b = -1;  ///< the point (a), or the edge a < b
  long long t = 0;     ///< on an edge: grid steps from a
};

LayoutPlace placeOf(const std::array<int, 4>& quad, long long n, long long p, long long q) {
  const bool pMin = p == 0, pMax = p == n, qMin = q == 0, qMax = q == n;
  if ((pMin || pMax) && (qMin || qMax)) {
    const std::size_t corner = pMin ? (qMin ? 0 : 3) : (qMin ? 1 : 2);
    return {LayoutPlace::kPoint, quad[corner], -1, 0};
  }
  int from = -1, to = -1;
  long long t = 0;
  if (qMin) {
    from = quad[0], to = quad[1], t = p;
  } else if (pMax) {
    from = quad[1], to = quad[2], t = q;
  } else if (qMax) {
    from = quad[3], to = quad[2], t = p;
  } else if (pMin) {
    from = quad[0], to = quad[3], t = q;
  } else {
    return {};
  }
  if (from > to) {
    std::swap(from, to);
    t = n - t;
  }
  return {LayoutPlace::kEdge, from, to, t};
}

/// Splits the prism over a triangle (bottom ids b, top ids t, same order) into 3 tets, cutting
/// every quadrilateral side through its smallest vertex id (so that neighbours agree).
void addPrism(Assembly& assembly, const std::array<VertexId, 6>& ids,
              const std::array<GridPoint, 6>& grid) {
  // Relabel so that the smallest id is at position 0: rotate the triangle and, if the smallest
  // id is on top, swap bottom and top (orientation is fixed by addTet).
  std::size_t m = 0;
  for (std::size_t i = 1; i < 6; ++i)
    if (ids[i] < ids[m]) m = i;
  const std::size_t rot = m % 3;
  const bool top = m >= 3;
  std::array<std::size_t, 6> at{};
  for (std::size_t i = 0; i < 3; ++i) {
    at[i] = (i + rot) % 3 + (top ? 3 : 0);
    at[i + 3] = (i + rot) % 3 + (top ? 0 : 3);
  }
  auto tet = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
    assembly.addTet({ids[at[a]], ids[at[b]], ids[at[c]], ids[at[d]]},
                    {grid[at[a]], grid[at[b]], grid[at[c]], grid[at[d]]});
  };
  // Vertices 0, 1, 2 bottom, 3, 4, 5 above them; the side (1, 2, 5, 4) decides the split.
  if (std::min(ids[at[1]], ids[at[5]]) < std::min(ids[at[2]], ids[at[4]])) {
    tet(0, 1, 2, 5);
    tet(0, 1, 5, 4);
  } else {
    tet(0, 1, 2, 4);
    tet(0, 2, 5, 4);
  }
  tet(0, 4, 5, 3);
}

}  // namespace

SeamlessMap extrudeQuadLayout(const QuadLayout& layout, const ExtrusionOptions& o) {
  requireArgument(o.side >= 1 && o.height >= 1 && o.subdivision >= 1,
                  "extrusion side, height and subdivision must be at least 1");
  const LayoutUse uses = checkLayout(layout);
  const long long s = o.subdivision;
  const long long n = static_cast<long long>(o.side) * s;
  const long long m = static_cast<long long>(o.height) * s;
  requireArgument(cellCount(layout.quads.size() * static_cast<std::uint64_t>(n),
                            static_cast<std::uint64_t>(n), static_cast<std::uint64_t>(m))
                      .has_value(),
                  "extruded quad layout is too large");
  const double unit = 1.0 / static_cast<double>(s);
  auto point = [&](int i) { return layout.points[static_cast<std::size_t>(i)]; };

  Assembly assembly;
  std::vector<std::size_t> tetQuad;
  std::map<std::array<long long, 6>, VertexId> ids;
  auto vertex = [&](std::size_t qi, long long p, long long q, long long l) {
    const auto& quad = layout.quads[qi];
    const LayoutPlace place = placeOf(quad, n, p, q);
    std::array<long long, 6> key{};
    Point2 xy{};
    if (place.kind == LayoutPlace::kPoint) {
      key = {0, place.a, 0, 0, 0, l};
      xy = point(place.a);
    } else if (place.kind == LayoutPlace::kEdge) {
      key = {1, place.a, place.b, place.t, 0, l};
      const double f = static_cast<double>(place.t) / static_cast<double>(n);
      const Point2 a = point(place.a), b = point(place.b);
      xy = {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])};
    } else {
      key = {2, static_cast<long long>(qi), p, q, 0, l};
      const double u = static_cast<double>(p) / static_cast<double>(n);
      const double v = static_cast<double>(q) / static_cast<double>(n);
      const std::array<double, 4> w{(1 - u) * (1 - v), u * (1 - v), u * v, (1 - u) * v};
      for (std::size_t c = 0; c < 4; ++c) {
        xy[0] += w[c] * point(quad[c])[0];
        xy[1] += w[c] * point(quad[c])[1];
      }
    }
    const auto [it, inserted] = ids.try_emplace(key, VertexId());
    if (inserted)
      it->second = assembly.positions.push_back(Vec3d(xy[0], xy[1], static_cast<double>(l) * unit));
    return it->second;
  };

  for (std::size_t qi = 0; qi < layout.quads.size(); ++qi) {
    for (long long l = 0; l < m; ++l) {
      for (long long q = 0; q < n; ++q) {
        for (long long p = 0; p < n; ++p) {
          const std::array<std::array<long long, 2>, 4> cell{
              {{p, q}, {p + 1, q}, {p + 1, q + 1}, {p, q + 1}}};
          for (const std::array<std::size_t, 3>& tri :
               {std::array<std::size_t, 3>{0, 1, 2}, std::array<std::size_t, 3>{0, 2, 3}}) {
            std::array<VertexId, 6> vid{};
            std::array<GridPoint, 6> grid{};
            for (std::size_t i = 0; i < 3; ++i) {
              const auto& c = cell[tri[i]];
              vid[i] = vertex(qi, c[0], c[1], l);
              vid[i + 3] = vertex(qi, c[0], c[1], l + 1);
              grid[i] = GridPoint(c[0], c[1], l);
              grid[i + 3] = GridPoint(c[0], c[1], l + 1);
            }
            addPrism(assembly, vid, grid);
            tetQuad.resize(assembly.tets.size(), qi);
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
      "generated:" + layout.name);
  for (TetId t : map.mesh.tets())
    requireArgument(map.mesh.signedVolume6(t) > 0,
                    "quad layout '" + layout.name + "' gives an inverted tet (tet " +
                        std::to_string(t.index()) + "); are its quads convex?");

  if (o.withWalls) {
    addBoundaryFaces(map.mesh, map.walls);
    addFacesWhere(
        map.mesh, assembly.grid,
        [n, &o](const GridPoint& a, const GridPoint& b, const GridPoint& c) {
          for (std::size_t ax = 0; ax < 2; ++ax) {
            if (!(ax == 0 ? o.wallsAtConstU : o.wallsAtConstV)) continue;
            for (long long side : {0LL, n})
              if (a[ax] == side && b[ax] == side && c[ax] == side) return true;
          }
          return false;
        },
        map.walls);
  }
  if (o.withFeatures) {
    // A parametric corner: a boundary layout point not met by exactly two quads.
    auto cornerPoint = [&](std::size_t qi, const GridPoint& g) {
      const LayoutPlace place = placeOf(layout.quads[qi], n, g[0], g[1]);
      if (place.kind != LayoutPlace::kPoint) return false;
      const PointUse& u = uses.points[static_cast<std::size_t>(place.a)];
      return u.boundary && u.quads != 2;
    };
    auto cap = [m](const GridPoint& g) { return g[2] == 0 || g[2] == m; };
    // Both ends on one side of the quad, and that side a boundary edge of the layout.
    auto alongBoundarySide = [&](std::size_t qi, const GridPoint& a, const GridPoint& b) {
      const auto& quad = layout.quads[qi];
      std::array<int, 2> side{-1, -1};
      if (a[1] == 0 && b[1] == 0)
        side = {quad[0], quad[1]};
      else if (a[0] == n && b[0] == n)
        side = {quad[1], quad[2]};
      else if (a[1] == n && b[1] == n)
        side = {quad[2], quad[3]};
      else if (a[0] == 0 && b[0] == 0)
        side = {quad[3], quad[0]};
      else
        return false;
      return uses.boundaryEdges.count({std::min(side[0], side[1]), std::max(side[0], side[1])}) > 0;
    };
    for (TetId t : map.mesh.tets()) {
      const std::size_t qi = tetQuad[t.index()];
      const auto& g = assembly.grid[t];
      for (std::size_t c = 0; c < 4; ++c)
        if (cap(g[c]) && cornerPoint(qi, g[c]))
          map.features.vertices.push_back(map.mesh.tetVertices(t)[c]);
      for (int e = 0; e < 6; ++e) {
        const auto& ec = mesh::kEdgeCorners[static_cast<std::size_t>(e)];
        const GridPoint& a = g[ec[0]];
        const GridPoint& b = g[ec[1]];
        const core::EdgeId edge = map.mesh.tetEdge(t, e);
        if (!map.mesh.isBoundary(edge)) continue;
        const bool vertical = a[0] == b[0] && a[1] == b[1] && cornerPoint(qi, a);
        const bool rim = a[2] == b[2] && cap(a) && alongBoundarySide(qi, a, b);
        if (vertical || rim) map.features.edges.push_back(edge);
      }
    }
  }
  finishMarkers(map, o.withWalls, o.withFeatures);
  return map;
}

QuadLayout singularPairLayout(int valenceA, int valenceB) {
  for (int k : {valenceA, valenceB})
    requireArgument(k >= 3 && k <= 6, "polygon valence " + std::to_string(k) + " is not in 3..6");
  QuadLayout layout;
  layout.name = "singular-pair-" + std::to_string(valenceA) + "-" + std::to_string(valenceB);
  layout.points = {{0.0, -1.0}, {0.0, 1.0}};  // the shared edge A = 0, B = 1
  std::map<std::pair<int, int>, int> midpoints;
  auto addPoint = [&](Point2 p) {
    layout.points.push_back(p);
    return static_cast<int>(layout.points.size()) - 1;
  };
  // side: −1 = polygon left of the shared edge, +1 = right.
  auto addPolygon = [&](int k, double side) {
    const double pi = std::numbers::pi;
    const double apothem = 1.0 / std::tan(pi / k);
    const double radius = 1.0 / std::sin(pi / k);
    const Point2 centre{side * apothem, 0.0};
    // Counter-clockwise: left polygon A, B, …; right polygon B, A, ….
    std::vector<int> corners = side < 0 ? std::vector<int>{0, 1} : std::vector<int>{1, 0};
    const Point2& second = layout.points[static_cast<std::size_t>(corners[1])];
    const double start = std::atan2(second[1] - centre[1], second[0] - centre[0]);
    for (int j = 1; j + 1 < k; ++j) {
      const double angle = start + 2.0 * pi * j / k;
      corners.push_back(
          addPoint({centre[0] + radius * std::cos(angle), centre[1] + radius * std::sin(angle)}));
    }
    const int c = addPoint(centre);
    auto mid = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      const Point2 pa = layout.points[static_cast<std::size_t>(a)];
      const Point2 pb = layout.points[static_cast<std::size_t>(b)];
      const int id = addPoint({(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2});
      midpoints.emplace(key, id);
      return id;
    };
    const std::size_t kk = corners.size();
    for (std::size_t i = 0; i < kk; ++i) {
      const int here = corners[i];
      const int next = corners[(i + 1) % kk];
      const int prev = corners[(i + kk - 1) % kk];
      layout.quads.push_back({here, mid(here, next), c, mid(prev, here)});
    }
  };
  addPolygon(valenceA, -1.0);
  addPolygon(valenceB, +1.0);
  return layout;
}

QuadLayout gridLayout(int nx, int ny, const std::vector<std::array<int, 2>>& holes) {
  requireArgument(nx >= 1 && ny >= 1 && nx <= 1000 && ny <= 1000,
                  "grid layout size must be in 1..1000");
  std::set<std::array<int, 2>> skip;
  for (const auto& h : holes) {
    requireArgument(h[0] >= 0 && h[0] < nx && h[1] >= 0 && h[1] < ny,
                    "grid layout hole (" + std::to_string(h[0]) + ", " + std::to_string(h[1]) +
                        ") is outside the grid");
    skip.insert(h);
  }
  QuadLayout layout;
  layout.name = "grid-" + std::to_string(nx) + "x" + std::to_string(ny);
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) layout.points.push_back({2.0 * i, 2.0 * j});
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      if (!skip.contains({i, j}))
        layout.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  requireArgument(!layout.quads.empty(), "grid layout: every cell is a hole");
  // Unused points would be isolated vertices of the tet mesh: drop them.
  std::vector<int> renumber(layout.points.size(), -1);
  std::vector<Point2> used;
  for (auto& q : layout.quads)
    for (int& v : q) {
      int& r = renumber[static_cast<std::size_t>(v)];
      if (r < 0) {
        r = static_cast<int>(used.size());
        used.push_back(layout.points[static_cast<std::size_t>(v)]);
      }
      v = r;
    }
  layout.points = std::move(used);
  // A point met only diagonally by two quads is not a manifold layout point: the extrusion
  // would be pinched along an edge.
  std::vector<int> uses(layout.points.size(), 0);
  std::map<std::pair<int, int>, int> edges;
  for (const auto& q : layout.quads)
    for (int i = 0; i < 4; ++i) {
      ++uses[static_cast<std::size_t>(q[static_cast<std::size_t>(i)])];
      const int a = q[static_cast<std::size_t>(i)], b = q[static_cast<std::size_t>((i + 1) % 4)];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<int> boundaryDegree(layout.points.size(), 0);
  for (const auto& [e, n] : edges)
    if (n == 1) {
      ++boundaryDegree[static_cast<std::size_t>(e.first)];
      ++boundaryDegree[static_cast<std::size_t>(e.second)];
    }
  for (std::size_t v = 0; v < boundaryDegree.size(); ++v)
    requireArgument(boundaryDegree[v] == 0 || boundaryDegree[v] == 2,
                    "grid layout: the holes make a non-manifold point (cells meeting at a corner "
                    "only)");
  return layout;
}

QuadLayout tunnelsLayout(int tunnels) {
  requireArgument(tunnels >= 1 && tunnels <= 100, "the number of tunnels must be in 1..100");
  std::vector<std::array<int, 2>> holes;
  for (int i = 0; i < tunnels; ++i) holes.push_back({2 * i + 1, 1});
  QuadLayout layout = gridLayout(2 * tunnels + 1, 3, holes);
  layout.name = "tunnels-" + std::to_string(tunnels);
  return layout;
}

QuadLayout ringLayout() {
  QuadLayout layout;
  layout.name = "ring";
  // Outer corners 0..3, inner corners 4..7, counter-clockwise from (−, −).
  layout.points = {{-3, -3}, {3, -3}, {3, 3}, {-3, 3}, {-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  layout.quads = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  return layout;
}

QuadLayout bentBarLayout(int arm) {
  requireArgument(arm >= 1 && arm <= 100, "the bent bar's arm length must be in 1..100");
  const int nx = arm + 2;
  std::vector<std::array<int, 2>> holes;
  for (int i = 1; i + 1 < nx; ++i) holes.push_back({i, 1});
  holes.push_back({nx / 2, 0});
  QuadLayout layout = gridLayout(nx, 3, holes);
  layout.name = "bent-bar-" + std::to_string(arm);
  return layout;
}

}  // namespace flexhex::generate
