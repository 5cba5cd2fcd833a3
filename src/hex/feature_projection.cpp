// Nearest points on feature curves and surfaces.
#include "flexhex/hex/feature_projection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace flexhex::hex {

using core::Vec3d;

namespace {

double norm2(const Vec3d& v) {
  return core::dot(v, v);
}

/// Squared distance from p to the box [lo, hi] (0 inside).
double boxDistance2(const Vec3d& p, const Vec3d& lo, const Vec3d& hi) {
  double d2 = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    const double d = std::max({lo[a] - p[a], p[a] - hi[a], 0.0});
    d2 += d * d;
  }
  return d2;
}

/// v / |v|, or zero for a zero vector (a degenerate segment or triangle).
Vec3d unit(const Vec3d& v) {
  const double l = std::sqrt(norm2(v));
  return l > 0 ? v * (1 / l) : Vec3d();
}

}  // namespace

Vec3d closestOnSegment(const Segment& s, const Vec3d& p) {
  const Vec3d d = s[1] - s[0];
  const double l2 = norm2(d);
  if (l2 == 0) return s[0];
  const double t = std::clamp(core::dot(p - s[0], d) / l2, 0.0, 1.0);
  return s[0] + d * t;
}

Vec3d closestOnTriangle(const Triangle& t, const Vec3d& p) {
  // Region test on the barycentric coordinates of p's projection onto the triangle's plane;
  // outside the triangle the nearest point is on the nearest edge.
  const Vec3d ab = t[1] - t[0], ac = t[2] - t[0], ap = p - t[0];
  const Vec3d n = core::cross(ab, ac);
  const double n2 = norm2(n);
  if (n2 > 0) {
    const Vec3d q = p - n * (core::dot(ap, n) / n2);
    const Vec3d aq = q - t[0];
    const double v = core::dot(core::cross(aq, ac), n) / n2;
    const double w = core::dot(core::cross(ab, aq), n) / n2;
    if (v >= 0 && w >= 0 && v + w <= 1) return q;
  }
  Vec3d best = closestOnSegment({t[0], t[1]}, p);
  for (const Segment& e : {Segment{t[1], t[2]}, Segment{t[2], t[0]}}) {
    const Vec3d c = closestOnSegment(e, p);
    if (norm2(c - p) < norm2(best - p)) best = c;
  }
  return best;
}

SurfaceProjector::SurfaceProjector(std::vector<Triangle> triangles)
    : triangles_(std::move(triangles)) {
  if (triangles_.empty()) return;
  const double inf = std::numeric_limits<double>::infinity();
  lo_ = Vec3d(inf, inf, inf);
  hi_ = Vec3d(-inf, -inf, -inf);
  double edges = 0;
  for (const Triangle& t : triangles_) {
    for (const Vec3d& x : t)
      for (std::size_t a = 0; a < 3; ++a) {
        lo_[a] = std::min(lo_[a], x[a]);
        hi_[a] = std::max(hi_[a], x[a]);
      }
    edges += std::sqrt(norm2(t[1] - t[0])) + std::sqrt(norm2(t[2] - t[1])) +
             std::sqrt(norm2(t[0] - t[2]));
  }
  // Buckets about two triangle edges wide, at most 64 per axis.
  const double mean = edges / (3.0 * static_cast<double>(triangles_.size()));
  double extent = 0;
  for (std::size_t a = 0; a < 3; ++a) extent = std::max(extent, hi_[a] - lo_[a]);
  cell_ = std::max({2 * mean, extent / 64, 1e-300});
  long total = 1;
  for (std::size_t a = 0; a < 3; ++a) {
    cells_[a] = std::max(1L, static_cast<long>(std::ceil((hi_[a] - lo_[a]) / cell_)));
    total *= cells_[a];
  }
  std::vector<std::vector<std::uint32_t>> buckets(static_cast<std::size_t>(total));
  boxes_.reserve(triangles_.size());
  for (std::size_t k = 0; k < triangles_.size(); ++k) {
    Vec3d tlo = triangles_[k][0], thi = triangles_[k][0];
    for (const Vec3d& x : triangles_[k])
      for (std::size_t a = 0; a < 3; ++a) {
        tlo[a] = std::min(tlo[a], x[a]);
        thi[a] = std::max(thi[a], x[a]);
      }
    boxes_.push_back({tlo, thi});
    const auto c0 = cellOf(tlo), c1 = cellOf(thi);
    for (long z = c0[2]; z <= c1[2]; ++z)
      for (long y = c0[1]; y <= c1[1]; ++y)
        for (long x = c0[0]; x <= c1[0]; ++x)
          buckets[static_cast<std::size_t>(x + cells_[0] * (y + cells_[1] * z))].push_back(
              static_cast<std::uint32_t>(k));
  }
  offsets_.push_back(0);
  for (const auto& b : buckets) {
    items_.insert(items_.end(), b.begin(), b.end());
    offsets_.push_back(static_cast<std::uint32_t>(items_.size()));
  }
}

std::array<long, 3> SurfaceProjector::cellOf(const Vec3d& p) const {
  std::array<long, 3> c{};
  for (std::size_t a = 0; a < 3; ++a)
    c[a] = std::clamp(static_cast<long>(std::floor((p[a] - lo_[a]) / cell_)), 0L, cells_[a] - 1);
  return c;
}

Vec3d SurfaceProjector::cellLow(const std::array<long, 3>& c) const {
  return Vec3d(lo_[0] + static_cast<double>(c[0]) * cell_,
               lo_[1] + static_cast<double>(c[1]) * cell_,
               lo_[2] + static_cast<double>(c[2]) * cell_);
}

Vec3d SurfaceProjector::project(const Vec3d& p, Vec3d* normal, std::size_t* hint) const {
  if (normal) *normal = Vec3d();
  if (triangles_.empty()) return p;
  Vec3d best;
  const std::size_t k = nearest(p, best, hint ? *hint : kNoHint);
  if (hint) *hint = k;
  if (normal) {
    const Triangle& t = triangles_[k];
    *normal = unit(core::cross(t[1] - t[0], t[2] - t[0]));
  }
  return best;
}

std::size_t SurfaceProjector::nearest(const Vec3d& p, Vec3d& point, std::size_t hint) const {
  point = p;
  if (triangles_.empty()) return 0;
  const std::array<long, 3> center = cellOf(p);
  // Distance from p to the grid box, so that ring r's buckets are at least (r − 1)·cell away.
  double outside = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    const double d = std::max({lo_[a] - p[a], p[a] - hi_[a], 0.0});
    outside += d * d;
  }
  outside = std::sqrt(outside);
  Vec3d best = p;
  double bestD = std::numeric_limits<double>::infinity();
  std::size_t bestTriangle = 0;
  if (hint < triangles_.size()) {
    best = closestOnTriangle(triangles_[hint], p);
    bestD = norm2(best - p);
    bestTriangle = hint;
  }
  const long maxRing = std::max({cells_[0], cells_[1], cells_[2]});
  for (long r = 0; r <= maxRing; ++r) {
    for (long z = center[2] - r; z <= center[2] + r; ++z)
      for (long y = center[1] - r; y <= center[1] + r; ++y)
        for (long x = center[0] - r; x <= center[0] + r; ++x) {
          if (std::max(
                  {std::abs(x - center[0]), std::abs(y - center[1]), std::abs(z - center[2])}) != r)
            continue;  // only the ring's shell
          if (x < 0 || y < 0 || z < 0 || x >= cells_[0] || y >= cells_[1] || z >= cells_[2])
            continue;
          // A bucket (or a triangle's box) no closer than the best point so far cannot hold
          // a closer point: skip it before the exact test (most of a ring's buckets, and
          // most triangles of a bucket, once a point near p is known).
          const std::array<long, 3> cell{x, y, z};
          if (boxDistance2(p, cellLow(cell), cellLow(cell) + Vec3d(cell_, cell_, cell_)) >= bestD)
            continue;
          const auto b = static_cast<std::size_t>(x + cells_[0] * (y + cells_[1] * z));
          for (std::uint32_t k = offsets_[b]; k < offsets_[b + 1]; ++k) {
            if (boxDistance2(p, boxes_[items_[k]][0], boxes_[items_[k]][1]) >= bestD) continue;
            const Vec3d c = closestOnTriangle(triangles_[items_[k]], p);
            const double d = norm2(c - p);
            if (d < bestD) {
              bestD = d;
              best = c;
              bestTriangle = items_[k];
            }
          }
        }
    // Anything in ring r + 1 or beyond is at least √(outside² + (r·cell)²) away, and at least
    // as far as the nearest wall of the box of rings 0…r (when p is inside that box).
    const double ring = static_cast<double>(r) * cell_;
    if (bestD < std::numeric_limits<double>::infinity()) {
      if (outside * outside + ring * ring >= bestD) break;
      double wall = std::numeric_limits<double>::infinity();
      for (std::size_t a = 0; a < 3; ++a) {
        const double low = lo_[a] + static_cast<double>(center[a] - r) * cell_;
        const double high = lo_[a] + static_cast<double>(center[a] + r + 1) * cell_;
        wall = std::min({wall, p[a] - low, high - p[a]});
      }
      if (wall > 0 && wall * wall >= bestD) break;
    }
  }
  point = best;
  return bestTriangle;
}

namespace {

std::vector<Triangle> asTriangles(const std::vector<Segment>& segments) {
  std::vector<Triangle> t;
  t.reserve(segments.size());
  for (const Segment& s : segments) t.push_back({s[0], s[1], s[1]});
  return t;
}

}  // namespace

PolylineProjector::PolylineProjector(std::vector<Segment> segments)
    : grid_(asTriangles(segments)) {}

Vec3d PolylineProjector::project(const Vec3d& p, Vec3d* tangent, std::size_t* hint) const {
  if (tangent) *tangent = Vec3d();
  if (grid_.empty()) return p;
  Vec3d best;
  const std::size_t k = grid_.nearest(p, best, hint ? *hint : SurfaceProjector::kNoHint);
  if (hint) *hint = k;
  const Triangle& t = grid_.triangle(k);
  if (tangent) *tangent = unit(t[1] - t[0]);
  return best;
}

FeatureProjectors::FeatureProjectors(const mesh::SeamlessMap& map, const tmesh::TMesh& tm) {
  std::map<std::uint32_t, std::vector<Segment>> curves;
  for (const tmesh::Arc& arc : tm.arcs) {
    if (!arc.isFeature()) continue;
    auto& segs = curves[static_cast<std::uint32_t>(arc.featureCurve.index())];
    for (std::size_t i = 0; i + 1 < arc.vertices.size(); ++i)
      segs.push_back({map.mesh.position(arc.vertices[i]), map.mesh.position(arc.vertices[i + 1])});
  }
  for (auto& [id, segs] : curves) curves_.emplace(id, PolylineProjector(std::move(segs)));
  std::map<std::uint32_t, std::vector<Triangle>> surfaces;
  std::vector<Triangle> boundary;
  auto triangle = [&](core::FaceId f) {
    const auto& v = map.mesh.faceVertices(f);
    return Triangle{map.mesh.position(v[0]), map.mesh.position(v[1]), map.mesh.position(v[2])};
  };
  for (const tmesh::Patch& patch : tm.patches) {
    for (core::FaceId f : patch.faces) {
      if (patch.featureSurface.isValid())
        surfaces[static_cast<std::uint32_t>(patch.featureSurface.index())].push_back(triangle(f));
      if (patch.isBoundary()) boundary.push_back(triangle(f));
    }
  }
  for (auto& [id, tris] : surfaces) surfaces_.emplace(id, SurfaceProjector(std::move(tris)));
  boundary_ = SurfaceProjector(std::move(boundary));
}

Vec3d FeatureProjectors::onCurve(core::FeatureCurveId c, const Vec3d& p, Vec3d* tangent,
                                 std::size_t* hint) const {
  if (tangent) *tangent = Vec3d();
  if (!c.isValid()) return p;
  const auto it = curves_.find(static_cast<std::uint32_t>(c.index()));
  return it == curves_.end() ? p : it->second.project(p, tangent, hint);
}

Vec3d FeatureProjectors::onSurface(core::FeatureSurfaceId s, const Vec3d& p, Vec3d* normal,
                                   std::size_t* hint) const {
  if (s.isValid()) {
    const auto it = surfaces_.find(static_cast<std::uint32_t>(s.index()));
    if (it != surfaces_.end()) return it->second.project(p, normal, hint);
  }
  return boundary_.project(p, normal, hint);
}

}  // namespace flexhex::hex
