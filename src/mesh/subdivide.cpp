// Regular 1:8 subdivision of a seamless map at exact edge midpoints (see subdivide.hpp).
#include "flexhex/mesh/subdivide.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "flexhex/core/error.hpp"

namespace flexhex::mesh {
namespace {

using core::Error;
using core::ErrorCode;

// Child vertex slots inside a parent tet: 0..3 its corners, 4 + e the midpoint of local edge e
// (kEdgeCorners: e0 = 01, e1 = 02, e2 = 03, e3 = 12, e4 = 13, e5 = 23).
using Slots = std::array<int, 4>;
constexpr int kNumSlots = 10;

// Corner tet i is the parent scaled by 1/2 about corner i, corners in the parent's order, so
// it has the parent's orientation.
constexpr std::array<Slots, 4> kCornerTets{
    {{0, 4, 5, 6}, {4, 1, 7, 8}, {5, 7, 2, 9}, {6, 8, 9, 3}}};

// The octahedron's three diagonals (opposite midpoints) and, for each, the other four midpoints
// in cyclic order around it (consecutive ones are midpoints of edges sharing a corner).
struct Diagonal {
  std::array<int, 2> ends;
  std::array<int, 4> ring;
};
constexpr std::array<Diagonal, 3> kDiagonals{{
    {{4, 9}, {5, 6, 8, 7}},  // m01–m23 around m02, m03, m13, m12
    {{5, 8}, {4, 6, 9, 7}},  // m02–m13 around m01, m03, m23, m12
    {{6, 7}, {4, 5, 9, 8}},  // m03–m12 around m01, m02, m23, m13
}};

// Slot positions in the reference tet scaled by 2 (corners 0, 2e_x, 2e_y, 2e_z), so that all
// midpoints are integer points; the orientation of a slot tuple there is its orientation in
// every affine image of the parent.
constexpr std::array<std::array<int, 3>, kNumSlots> referenceSlots() {
  std::array<std::array<int, 3>, kNumSlots> p{};
  p[1] = {2, 0, 0};
  p[2] = {0, 2, 0};
  p[3] = {0, 0, 2};
  for (std::size_t e = 0; e < 6; ++e) {
    const auto& c = kEdgeCorners[e];
    for (std::size_t k = 0; k < 3; ++k)
      p[4 + e][k] =
          (p[static_cast<std::size_t>(c[0])][k] + p[static_cast<std::size_t>(c[1])][k]) / 2;
  }
  return p;
}

constexpr int referenceVolume6(const Slots& s) {
  constexpr auto p = referenceSlots();
  std::array<std::array<int, 3>, 3> d{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < 3; ++k)
      d[i][k] = p[static_cast<std::size_t>(s[i + 1])][k] - p[static_cast<std::size_t>(s[0])][k];
  return d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) -
         d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
         d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
}

// The 4 octahedron tets for each diagonal, positively oriented.
constexpr std::array<std::array<Slots, 4>, 3> octahedronTets() {
  std::array<std::array<Slots, 4>, 3> out{};
  for (std::size_t d = 0; d < 3; ++d) {
    const Diagonal& g = kDiagonals[d];
    for (std::size_t i = 0; i < 4; ++i) {
      Slots s{g.ends[0], g.ends[1], g.ring[i], g.ring[(i + 1) % 4]};
      if (referenceVolume6(s) < 0) std::swap(s[2], s[3]);
      out[d][i] = s;
    }
  }
  return out;
}
constexpr auto kOctahedronTets = octahedronTets();

static_assert(
    [] {
      for (const Slots& s : kCornerTets)
        if (referenceVolume6(s) != 1) return false;
      for (const auto& tets : kOctahedronTets)
        for (const Slots& s : tets)
          if (referenceVolume6(s) != 1) return false;
      return true;
    }(),
    "each of the 8 children has 1/8 of the parent's volume (8/6 / 8 in the ×2 reference)");

template <class T>
void sortUnique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

FaceId requireFace(const TetMesh& mesh, VertexId a, VertexId b, VertexId c) {
  // `a` is always a midpoint: its star is small (findFace walks the star of its first vertex).
  const FaceId f = mesh.findFace(a, b, c);
  core::require(f.isValid(), "subdivide: a sub-triangle of a parent face is not a mesh face");
  return f;
}

EdgeId requireEdge(const TetMesh& mesh, VertexId a, VertexId b) {
  const EdgeId e = mesh.findEdge(a, b);
  core::require(e.isValid(), "subdivide: an edge half is not a mesh edge");
  return e;
}

SeamlessMap subdivideOnce(const SeamlessMap& in) {
  const TetMesh& m = in.mesh;
  const std::size_t nV = m.numVertices();
  const std::size_t nT = m.numTets();
  auto midpoint = [&](EdgeId e) { return VertexId::fromIndex(nV + e.index()); };

  IdVector<VertexId, Vec3d> positions;
  positions.reserve(nV + m.numEdges());
  for (VertexId v : m.vertices()) positions.push_back(m.position(v));
  for (EdgeId e : m.edges()) {
    const auto& ev = m.edgeVertices(e);
    positions.push_back((m.position(ev[0]) + m.position(ev[1])) * 0.5);
  }

  IdVector<TetId, TetVertices> tets;
  ParamStore params;
  TetParams corners;
  tets.reserve(8 * nT);
  params.reserve(8 * nT);
  std::array<VertexId, kNumSlots> ids;
  std::array<Vec3Q, kNumSlots> q;
  std::array<Vec3d, kNumSlots> x;
  auto emit = [&](const Slots& s) {
    tets.push_back({ids[s[0]], ids[s[1]], ids[s[2]], ids[s[3]]});
    for (std::size_t c = 0; c < 4; ++c) corners[c] = q[s[c]];
    params.push_back(corners);
  };
  for (TetId t : m.tets()) {
    const TetVertices& tv = m.tetVertices(t);
    in.params.load(t, corners);
    for (std::size_t c = 0; c < 4; ++c) {
      ids[c] = tv[c];
      q[c] = corners[c];
      x[c] = m.position(tv[c]);
    }
    for (std::size_t e = 0; e < 6; ++e) {
      const auto a = static_cast<std::size_t>(kEdgeCorners[e][0]);
      const auto b = static_cast<std::size_t>(kEdgeCorners[e][1]);
      ids[4 + e] = midpoint(m.tetEdge(t, static_cast<int>(e)));
      x[4 + e] = positions[ids[4 + e]];
      for (std::size_t k = 0; k < 3; ++k) {
        // Exact midpoint in this tet's chart: (a + b) / 2 (mpq_div_2exp keeps it canonical).
        mpq_add(q[4 + e][k].get_mpq_t(), q[a][k].get_mpq_t(), q[b][k].get_mpq_t());
        mpq_div_2exp(q[4 + e][k].get_mpq_t(), q[4 + e][k].get_mpq_t(), 1);
      }
    }
    std::size_t best = 0;
    double bestLength = 0;
    for (std::size_t d = 0; d < 3; ++d) {
      const Vec3d diff = x[static_cast<std::size_t>(kDiagonals[d].ends[1])] -
                         x[static_cast<std::size_t>(kDiagonals[d].ends[0])];
      const double length = core::dot(diff, diff);
      if (d == 0 || length < bestLength) {
        best = d;
        bestLength = length;
      }
    }
    for (const Slots& s : kCornerTets) emit(s);
    for (const Slots& s : kOctahedronTets[best]) emit(s);
  }

  SeamlessMap out;
  out.mesh = TetMesh(std::move(positions), std::move(tets));
  out.params = std::move(params);
  const TetMesh& fine = out.mesh;

  // Walls (with their distances) and feature faces: the 4 sub-triangles of each.
  auto splitFace = [&](FaceId f, auto&& sink) {
    const auto& v = m.faceVertices(f);
    const VertexId ab = midpoint(requireEdge(m, v[0], v[1]));
    const VertexId bc = midpoint(requireEdge(m, v[1], v[2]));
    const VertexId ac = midpoint(requireEdge(m, v[0], v[2]));
    sink(requireFace(fine, ab, v[0], ac));
    sink(requireFace(fine, ab, v[1], bc));
    sink(requireFace(fine, ac, bc, v[2]));
    sink(requireFace(fine, ab, bc, ac));
  };
  const bool withDistances = in.wallDistances.size() == in.walls.size();
  std::vector<std::pair<FaceId, double>> walls;
  walls.reserve(4 * in.walls.size());
  for (std::size_t i = 0; i < in.walls.size(); ++i) {
    const double dist = withDistances ? in.wallDistances[i] : 0.0;
    splitFace(in.walls[i], [&](FaceId f) { walls.emplace_back(f, dist); });
  }
  std::sort(walls.begin(), walls.end());
  walls.erase(std::unique(walls.begin(), walls.end(),
                          [](const auto& a, const auto& b) { return a.first == b.first; }),
              walls.end());
  for (const auto& [f, dist] : walls) {
    out.walls.push_back(f);
    if (withDistances) out.wallDistances.push_back(dist);
  }
  for (FaceId f : in.features.faces)
    splitFace(f, [&](FaceId g) { out.features.faces.push_back(g); });
  for (EdgeId e : in.features.edges) {
    const auto& v = m.edgeVertices(e);
    out.features.edges.push_back(requireEdge(fine, midpoint(e), v[0]));
    out.features.edges.push_back(requireEdge(fine, midpoint(e), v[1]));
  }
  out.features.vertices = in.features.vertices;
  sortUnique(out.features.faces);
  sortUnique(out.features.edges);
  sortUnique(out.features.vertices);

  refreshDoubleParams(out);
  out.exactSyntax = in.exactSyntax;
  out.hasWallSection = in.hasWallSection;
  out.source = in.source;
  return out;
}

}  // namespace

SeamlessMap subdivide(const SeamlessMap& map, const SubdivideOptions& options) {
  if (options.levels < 1)
    throw Error(ErrorCode::kInvalidArgument,
                "subdivision levels must be at least 1, not " + std::to_string(options.levels));
  if (map.params.size() != map.mesh.numTets())
    throw Error(ErrorCode::kInvalidInput, "subdivide: " + std::to_string(map.params.size()) +
                                              " parameter sets for " +
                                              std::to_string(map.mesh.numTets()) + " tets");
  std::size_t tets = map.mesh.numTets();
  for (int level = 0; level < options.levels; ++level) {
    if (tets > options.maxTets / 8)
      throw Error(ErrorCode::kInvalidArgument, "subdividing " + std::to_string(map.mesh.numTets()) +
                                                   " tets " + std::to_string(options.levels) +
                                                   " times would exceed " +
                                                   std::to_string(options.maxTets) + " tets");
    tets *= 8;
  }
  SeamlessMap out = subdivideOnce(map);
  for (int level = 1; level < options.levels; ++level) out = subdivideOnce(out);
  out.source = map.source + " subdivided x8^" + std::to_string(options.levels);
  return out;
}

}  // namespace flexhex::mesh
