// Two-sided sampled distance between a hex mesh's boundary and the input surface.
#include "flexhex/hex/surface_distance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "flexhex/core/stopwatch.hpp"

namespace flexhex::hex {

using core::Vec3d;

namespace {

double length(const Vec3d& v) {
  return std::sqrt(core::dot(v, v));
}

double triangleArea(const Triangle& t) {
  return 0.5 * length(core::cross(t[1] - t[0], t[2] - t[0]));
}

using QuadCorners = std::array<Vec3d, 4>;

Vec3d bilinear(const QuadCorners& q, double u, double v) {
  return q[0] * ((1 - u) * (1 - v)) + q[1] * (u * (1 - v)) + q[2] * (u * v) + q[3] * ((1 - u) * v);
}

/// The four triangles joining the quad's edges to its bilinear centre.
std::array<Triangle, 4> quadFan(const QuadCorners& q) {
  const Vec3d c = (q[0] + q[1] + q[2] + q[3]) * 0.25;
  return {Triangle{q[0], q[1], c}, Triangle{q[1], q[2], c}, Triangle{q[2], q[3], c},
          Triangle{q[3], q[0], c}};
}

/// Samples per side for an element whose longest edge is `longest`: even (so that edge
/// midpoints and, for quads, the centre are samples) and within the options' bounds.
int perSide(double longest, double spacing, const SurfaceDistanceOptions& o) {
  double n = spacing > 0 ? std::ceil(longest / spacing) : o.minPerSide;
  n = std::clamp(n, static_cast<double>(o.minPerSide), static_cast<double>(o.maxPerSide));
  int k = static_cast<int>(n);
  return k + (k % 2);
}

/// Accumulates one direction: samples with weights and their distance to a target surface.
struct Accumulator {
  const SurfaceProjector& target;
  OneSidedDistance d;
  double weightSum = 0, weighted = 0;
  double bestSq = -1;
  std::size_t element = 0, worstElement = 0;  ///< the element being sampled / the worst one

  /// The last sample's nearest element: consecutive samples are close, so it bounds the
  /// search well (the distances found are exact either way).
  std::size_t hint = SurfaceProjector::kNoHint;

  void add(const Vec3d& p, double weight) {
    Vec3d q;
    hint = target.nearest(p, q, hint);
    const Vec3d e = q - p;
    const double sq = core::dot(e, e);
    if (sq > bestSq) {
      bestSq = sq;
      d.worst = p;
      d.worstTarget = q;
      worstElement = element;
    }
    weighted += weight * std::sqrt(sq);
    weightSum += weight;
    ++d.samples;
  }
  OneSidedDistance finish() {
    d.max = bestSq > 0 ? std::sqrt(bestSq) : 0;
    d.mean = weightSum > 0 ? weighted / weightSum : 0;
    return d;
  }
};

void sampleTriangle(const Triangle& t, int n, Accumulator& acc) {
  // Barycentric grid of order n (corners, edge points, interior) and the centroid.
  const double count = (n + 1) * (n + 2) / 2.0 + 1;
  const double w = triangleArea(t) / count;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double a = static_cast<double>(i) / n, b = static_cast<double>(j) / n;
      acc.add(t[0] * (1 - a - b) + t[1] * a + t[2] * b, w);
    }
  acc.add((t[0] + t[1] + t[2]) * (1.0 / 3), w);
}

void sampleQuad(const QuadCorners& q, int n, Accumulator& acc) {
  double area = 0;
  for (const Triangle& t : quadFan(q)) area += triangleArea(t);
  const double w = area / ((n + 1.0) * (n + 1.0));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      acc.add(bilinear(q, static_cast<double>(i) / n, static_cast<double>(j) / n), w);
}

}  // namespace

std::vector<Quad> boundaryQuads(const mesh::HexMesh& mesh) {
  // Faces bucketed by their smallest vertex (a counting sort of face numbers 6h + f, 4 bytes
  // each): equal faces share a bucket, and a bucket holds a few faces, compared pairwise.
  // Sorting all faces' vertex sets instead cost a 24-byte record per face and a third of a
  // second at 10⁶ hexes.
  const std::size_t faces = 6 * mesh.numHexes();
  auto key = [&](std::size_t face) {
    Quad k;
    for (std::size_t c = 0; c < 4; ++c)
      k[c] = mesh.hexes[face / 6][static_cast<std::size_t>(mesh::kHexFaces[face % 6][c])];
    std::sort(k.begin(), k.end());
    return k;
  };
  std::vector<std::uint32_t> offsets(mesh.numVertices() + 1, 0);
  for (std::size_t face = 0; face < faces; ++face) ++offsets[key(face)[0] + 1];
  for (std::size_t v = 0; v < mesh.numVertices(); ++v) offsets[v + 1] += offsets[v];
  std::vector<std::uint32_t> order(faces);
  {
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t face = 0; face < faces; ++face)
      order[fill[key(face)[0]]++] = static_cast<std::uint32_t>(face);
  }
  std::vector<std::uint8_t> once(faces, 0);
  std::vector<Quad> keys;
  for (std::size_t v = 0; v < mesh.numVertices(); ++v) {
    keys.clear();
    for (std::uint32_t i = offsets[v]; i < offsets[v + 1]; ++i) keys.push_back(key(order[i]));
    for (std::size_t i = 0; i < keys.size(); ++i)
      once[order[offsets[v] + i]] =
          std::count(keys.begin(), keys.end(), keys[i]) == 1 ? std::uint8_t{1} : std::uint8_t{0};
  }
  std::vector<Quad> quads;
  for (std::size_t face = 0; face < faces; ++face) {
    if (!once[face]) continue;
    Quad q;
    for (std::size_t c = 0; c < 4; ++c)
      q[c] = mesh.hexes[face / 6][static_cast<std::size_t>(mesh::kHexFaces[face % 6][c])];
    quads.push_back(q);
  }
  return quads;
}

std::vector<Triangle> boundaryTriangles(const mesh::TetMesh& mesh) {
  std::vector<Triangle> t;
  for (core::FaceId f : mesh.faces()) {
    if (!mesh.isBoundary(f)) continue;
    const auto& v = mesh.faceVertices(f);
    t.push_back({mesh.position(v[0]), mesh.position(v[1]), mesh.position(v[2])});
  }
  return t;
}

double SurfaceDistance::hausdorff() const {
  return std::max(inToOut.max, outToIn.max);
}

double SurfaceDistance::mean() const {
  return 0.5 * (inToOut.mean + outToIn.mean);
}

double SurfaceDistance::relative(double d) const {
  return diagonal > 0 ? d / diagonal : 0;
}

SurfaceDistance measureSurfaceDistance(const mesh::HexMesh& mesh,
                                       const std::vector<Triangle>& input,
                                       const SurfaceDistanceOptions& options) {
  return measureSurfaceDistance(mesh, boundaryQuads(mesh), input, options);
}

SurfaceDistance measureSurfaceDistance(const mesh::HexMesh& mesh, const std::vector<Quad>& quads,
                                       const std::vector<Triangle>& input,
                                       const SurfaceDistanceOptions& options) {
  core::Stopwatch watch;
  SurfaceDistance r;
  r.inputTriangles = input.size();
  r.outputQuads = quads.size();
  if (input.empty() || quads.empty()) {
    r.seconds = watch.seconds();
    return r;
  }
  const double inf = std::numeric_limits<double>::infinity();
  Vec3d lo(inf, inf, inf), hi(-inf, -inf, -inf);
  double inEdges = 0;
  for (const Triangle& t : input) {
    for (std::size_t c = 0; c < 3; ++c) {
      for (std::size_t a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], t[c][a]);
        hi[a] = std::max(hi[a], t[c][a]);
      }
      inEdges += length(t[(c + 1) % 3] - t[c]);
    }
  }
  r.diagonal = length(hi - lo);

  std::vector<QuadCorners> corners;
  corners.reserve(quads.size());
  std::vector<Triangle> fans;
  fans.reserve(4 * quads.size());
  double outEdges = 0;
  for (const Quad& q : quads) {
    QuadCorners c;
    for (std::size_t k = 0; k < 4; ++k) c[k] = mesh.positions[q[k]];
    for (std::size_t k = 0; k < 4; ++k) outEdges += length(c[(k + 1) % 4] - c[k]);
    for (const Triangle& t : quadFan(c)) fans.push_back(t);
    corners.push_back(c);
  }
  const double spacing =
      options.spacingFraction * std::min(inEdges / (3.0 * static_cast<double>(input.size())),
                                         outEdges / (4.0 * static_cast<double>(quads.size())));

  const SurfaceProjector inputSurface(input), outputSurface(std::move(fans));
  Accumulator in{outputSurface, {}}, out{inputSurface, {}};
  for (const Triangle& t : input) {
    const double longest =
        std::max({length(t[1] - t[0]), length(t[2] - t[1]), length(t[0] - t[2])});
    sampleTriangle(t, perSide(longest, spacing, options), in);
  }
  for (const QuadCorners& c : corners) {
    out.element = static_cast<std::size_t>(&c - corners.data());
    double longest = std::max(length(c[2] - c[0]), length(c[3] - c[1]));
    for (std::size_t k = 0; k < 4; ++k) longest = std::max(longest, length(c[(k + 1) % 4] - c[k]));
    sampleQuad(c, perSide(longest, spacing, options), out);
  }
  r.inToOut = in.finish();
  r.outToIn = out.finish();
  r.worstOutputQuad = quads[out.worstElement];
  r.seconds = watch.seconds();
  return r;
}

}  // namespace flexhex::hex
