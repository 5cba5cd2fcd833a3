// Greedy pull of boundary hex vertices onto input vertices the hex boundary misses.
#include "flexhex/hex/surface_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <span>

#include "flexhex/core/stopwatch.hpp"
#include "flexhex/hex/jacobian_certificate.hpp"
#include "flexhex/hex/quality.hpp"
#include "flexhex/hex/surface_distance.hpp"

namespace flexhex::hex {

using core::Vec3d;

namespace {

using Index = mesh::HexMesh::VertexIndex;

double dist(const Vec3d& a, const Vec3d& b) {
  const Vec3d d = a - b;
  return std::sqrt(core::dot(d, d));
}

/// CSR lists: for each of n keys, the items added for it.
struct Incidence {
  std::vector<std::uint32_t> offsets, items;
  template <class Each>
  void build(std::size_t n, std::size_t count, Each each) {
    offsets.assign(n + 1, 0);
    for (std::size_t i = 0; i < count; ++i) each(i, [&](Index v) { ++offsets[v + 1]; });
    for (std::size_t v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
    items.resize(offsets[n]);
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t i = 0; i < count; ++i)
      each(i, [&](Index v) { items[fill[v]++] = static_cast<std::uint32_t>(i); });
  }
  [[nodiscard]] std::span<const std::uint32_t> of(Index v) const {
    return {items.data() + offsets[v], items.data() + offsets[v + 1]};
  }
};

class Fitter {
 public:
  Fitter(PlacedHexMesh& placed, const std::vector<Quad>& quads, const std::vector<Triangle>& input,
         const SurfaceFitOptions& o)
      : placed_(placed), mesh_(placed.mesh), options_(o), input_(input), quads_(quads) {
    const std::size_t n = mesh_.numVertices();
    quadsAt_.build(n, quads_.size(), [&](std::size_t q, auto add) {
      for (Index v : quads_[q]) add(v);
    });
    hexesAt_.build(n, mesh_.numHexes(), [&](std::size_t h, auto add) {
      for (Index v : mesh_.hexes[h]) add(v);
    });
    // Mean boundary edge length at each boundary vertex (each quad edge at v counted from
    // both quads that share it, which does not change the mean).
    edge_.assign(n, 0);
    for (Index v = 0; v < n; ++v) {
      double sum = 0;
      int count = 0;
      for (std::uint32_t q : quadsAt_.of(v)) {
        const Quad& quad = quads_[q];
        const std::size_t k =
            static_cast<std::size_t>(std::find(quad.begin(), quad.end(), v) - quad.begin());
        sum += dist(mesh_.positions[v], mesh_.positions[quad[(k + 1) % 4]]) +
               dist(mesh_.positions[v], mesh_.positions[quad[(k + 3) % 4]]);
        count += 2;
      }
      edge_[v] = count > 0 ? sum / count : 0;
    }
    moved_.assign(n, false);
  }

  SurfaceFitReport run() {
    SurfaceFitReport report;
    if (quads_.empty() || input_.empty()) return report;
    struct Candidate {
      double distance;
      Vec3d point;
      std::uint32_t quad;
    };
    std::vector<Candidate> candidates;
    {
      std::vector<Triangle> fans;
      fans.reserve(4 * quads_.size());
      for (const Quad& q : quads_)
        for (const Triangle& t : fan(q)) fans.push_back(t);
      const SurfaceProjector output(std::move(fans));
      for (const Vec3d& x : inputVertices()) {
        Vec3d nearest;
        const auto q = static_cast<std::uint32_t>(output.nearest(x, nearest) / 4);
        const double d = dist(x, nearest);
        if (d > options_.threshold * quadEdge(q)) candidates.push_back({d, x, q});
      }
    }
    report.candidates = candidates.size();
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.distance > b.distance; });
    for (const Candidate& c : candidates) {
      const std::vector<std::uint32_t> around = neighbourhood(c.quad);
      const double now = distanceTo(c.point, around);
      if (now <= options_.threshold * quadEdge(c.quad)) continue;  // an earlier move fixed it
      // The nearest movable vertex in reach.
      Index best = 0;
      double bestD = std::numeric_limits<double>::infinity();
      for (std::uint32_t q : around)
        for (Index v : quads_[q]) {
          if (moved_[v] || placed_.constraint[v] != VertexConstraint::kSurface) continue;
          const double d = dist(mesh_.positions[v], c.point);
          if (d <= options_.searchRadius * edge_[v] && d < bestD) {
            bestD = d;
            best = v;
          }
        }
      if (!std::isfinite(bestD)) continue;
      if (tryMove(best, c.point, now)) {
        moved_[best] = true;
        ++report.moved;
        report.movedVertices.push_back(best);
      } else {
        ++report.rejected;
      }
    }
    return report;
  }

 private:
  [[nodiscard]] std::array<Triangle, 4> fan(const Quad& q) const {
    const auto& p = mesh_.positions;
    const Vec3d c = (p[q[0]] + p[q[1]] + p[q[2]] + p[q[3]]) * 0.25;
    return {Triangle{p[q[0]], p[q[1]], c}, Triangle{p[q[1]], p[q[2]], c},
            Triangle{p[q[2]], p[q[3]], c}, Triangle{p[q[3]], p[q[0]], c}};
  }

  [[nodiscard]] double quadEdge(std::uint32_t q) const {
    double s = 0;
    for (Index v : quads_[q]) s += edge_[v];
    return s / 4;
  }

  /// The input's vertices (each once).
  [[nodiscard]] std::vector<Vec3d> inputVertices() const {
    std::vector<Vec3d> v;
    v.reserve(3 * input_.size());
    for (const Triangle& t : input_) v.insert(v.end(), t.begin(), t.end());
    std::sort(v.begin(), v.end(), [](const Vec3d& a, const Vec3d& b) { return a.c < b.c; });
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
  }

  /// The boundary quads within two vertex rings of quad q.
  [[nodiscard]] std::vector<std::uint32_t> neighbourhood(std::uint32_t q) const {
    std::set<std::uint32_t> ring{q};
    for (int r = 0; r < 2; ++r) {
      const std::set<std::uint32_t> current = ring;
      for (std::uint32_t x : current)
        for (Index v : quads_[x])
          for (std::uint32_t y : quadsAt_.of(v)) ring.insert(y);
    }
    return {ring.begin(), ring.end()};
  }

  [[nodiscard]] double distanceTo(const Vec3d& x, const std::vector<std::uint32_t>& quads) const {
    double best = std::numeric_limits<double>::infinity();
    for (std::uint32_t q : quads)
      for (const Triangle& t : fan(quads_[q]))
        best = std::min(best, dist(x, closestOnTriangle(t, x)));
    return best;
  }

  /// Largest distance from samples of the boundary quads at v to the input surface.
  [[nodiscard]] double quadsToInput(Index v) const {
    double worst = 0;
    for (std::uint32_t q : quadsAt_.of(v)) {
      const Quad& quad = quads_[q];
      const auto& p = mesh_.positions;
      constexpr int kSides = 4;
      for (int i = 0; i <= kSides; ++i)
        for (int j = 0; j <= kSides; ++j) {
          const double u = static_cast<double>(i) / kSides, w = static_cast<double>(j) / kSides;
          const Vec3d s = p[quad[0]] * ((1 - u) * (1 - w)) + p[quad[1]] * (u * (1 - w)) +
                          p[quad[2]] * (u * w) + p[quad[3]] * ((1 - u) * w);
          worst = std::max(worst, dist(s, inputSurface().project(s)));
        }
    }
    return worst;
  }

  [[nodiscard]] const SurfaceProjector& inputSurface() const {
    if (inputProjector_.empty()) inputProjector_ = SurfaceProjector(input_);
    return inputProjector_;
  }

  [[nodiscard]] std::array<Vec3d, 8> corners(std::uint32_t h) const {
    std::array<Vec3d, 8> c;
    for (std::size_t k = 0; k < 8; ++k) c[k] = mesh_.positions[mesh_.hexes[h][k]];
    return c;
  }

  /// Moves v to x if the hexes around it stay good and the local two-sided distance (x and
  /// v's old position to the quads around v, those quads' samples to the input) goes down.
  bool tryMove(Index v, const Vec3d& x, double removed) {
    const Vec3d old = mesh_.positions[v];
    const double localBefore = std::max(removed, quadsToInput(v));
    std::vector<double> before;
    for (std::uint32_t h : hexesAt_.of(v)) before.push_back(scaledJacobian(corners(h)));
    mesh_.positions[v] = x;
    bool ok = true;
    std::size_t k = 0;
    for (std::uint32_t h : hexesAt_.of(v)) {
      const double floor = std::min(before[k++], options_.minScaledJacobian);
      if (scaledJacobian(corners(h)) < floor ||
          certifyHexJacobian(corners(h)).verdict != JacobianVerdict::kPositive) {
        ok = false;
        break;
      }
    }
    if (ok) {
      // The old position is an input surface point: the moved quads must still reach it.
      std::vector<std::uint32_t> local(quadsAt_.of(v).begin(), quadsAt_.of(v).end());
      for (std::uint32_t q : quadsAt_.of(v))
        for (Index w : quads_[q])
          for (std::uint32_t y : quadsAt_.of(w)) local.push_back(y);
      ok = std::max(quadsToInput(v), distanceTo(old, local)) < localBefore;
    }
    if (!ok) mesh_.positions[v] = old;
    return ok;
  }

  PlacedHexMesh& placed_;
  mesh::HexMesh& mesh_;
  SurfaceFitOptions options_;
  const std::vector<Triangle>& input_;
  mutable SurfaceProjector inputProjector_;
  const std::vector<Quad>& quads_;
  Incidence quadsAt_, hexesAt_;
  std::vector<double> edge_;
  std::vector<bool> moved_;
};

}  // namespace

SurfaceFitReport fitSurface(PlacedHexMesh& placed, const std::vector<Triangle>& input,
                            const SurfaceFitOptions& options) {
  return fitSurface(placed, boundaryQuads(placed.mesh), input, options);
}

SurfaceFitReport fitSurface(PlacedHexMesh& placed, const std::vector<Quad>& quads,
                            const std::vector<Triangle>& input, const SurfaceFitOptions& options) {
  core::Stopwatch watch;
  SurfaceFitReport r = Fitter(placed, quads, input, options).run();
  r.seconds = watch.seconds();
  return r;
}

}  // namespace flexhex::hex
