// Untangling and smoothing with feature projection (see untangle.hpp for the energy).
#include "flexhex/hex/untangle.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

#include "flexhex/core/stopwatch.hpp"
#include "flexhex/hex/feature_projection.hpp"
#include "flexhex/hex/quality.hpp"

namespace flexhex::hex {
namespace {

using core::Vec3d;

/// For each corner: its neighbours along local +x, +y, +z, ordered so that a right-handed
/// hex has positive determinant at every corner.
constexpr std::array<std::array<int, 3>, 8> kCornerFrames{
    {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}}};

double chi(double d, double eps) {
  return 0.5 * (d + std::sqrt(d * d + 4 * eps * eps));
}

class Improver {
 public:
  Improver(PlacedHexMesh& placed, const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
           const ImproveOptions& o)
      : p_(placed), x_(placed.mesh.positions), o_(o), features_(map, tm) {
    buildAdjacency();
    buildReferenceSizes(map, tm);
  }

  ImproveReport run() {
    core::Stopwatch clock;
    ImproveReport r;
    std::vector<double> sj = qualities();
    r.minScaledJacobianBefore = minOf(sj);
    r.invertedBefore = countNonPositive(sj);
    for (std::size_t v = 0; v < x_.size(); ++v)
      if (p_.constraint[v] != VertexConstraint::kFeatureNode) ++r.movableVertices;
    double eps = epsilonFor(minNormalizedDet());
    // The energy is not the minimum scaled Jacobian: keep the best state seen (fewest
    // non-positive hexes, then the largest minimum), never return a worse mesh.
    std::vector<Vec3d> best = x_;
    auto score = [](const std::vector<double>& q) {
      return std::pair(-static_cast<double>(countNonPositive(q)), minOf(q));
    };
    auto bestScore = score(sj);
    int stalled = 0;
    for (int sweep = 0; sweep < o_.maxSweeps; ++sweep) {
      const std::vector<std::uint32_t> active = activeVertices(sj);
      if (active.empty()) break;
      for (std::uint32_t v : active) relax(v, eps);
      ++r.sweeps;
      sj = qualities();
      const bool inverted = countNonPositive(sj) > 0;
      eps = epsilonFor(minNormalizedDet());
      const auto now = score(sj);
      if (now > std::pair(bestScore.first, bestScore.second + 1e-6)) {
        bestScore = now;
        best = x_;
        stalled = 0;
      } else {
        ++stalled;
      }
      if (!inverted && now.second >= o_.goodScaledJacobian) break;
      if (stalled >= 10) break;
    }
    x_ = best;
    sj = qualities();
    r.minScaledJacobianAfter = minOf(sj);
    r.invertedAfter = countNonPositive(sj);
    r.seconds = clock.seconds();
    return r;
  }

 private:
  void buildAdjacency() {
    const auto& hexes = p_.mesh.hexes;
    offsets_.assign(x_.size() + 1, 0);
    for (const auto& h : hexes)
      for (auto v : h) ++offsets_[v + 1];
    for (std::size_t i = 1; i < offsets_.size(); ++i) offsets_[i] += offsets_[i - 1];
    incident_.resize(offsets_.back());
    std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (std::size_t h = 0; h < hexes.size(); ++h)
      for (auto v : hexes[h]) {
        // A vertex may repeat in a degenerate hex; list the hex once.
        const auto begin = incident_.begin() + offsets_[v];
        const auto end = incident_.begin() + fill[v];
        if (std::find(begin, end, static_cast<std::uint32_t>(h)) == end)
          incident_[fill[v]++] = static_cast<std::uint32_t>(h);
      }
    count_.resize(x_.size());
    for (std::size_t v = 0; v < x_.size(); ++v) count_[v] = fill[v] - offsets_[v];
  }

  /// s_h = ∛(object volume of the hex's block / hexes of the block).
  void buildReferenceSizes(const mesh::SeamlessMap& map, const tmesh::TMesh& tm) {
    std::vector<double> volume(tm.blocks.size(), 0.0);
    std::vector<double> hexesInBlock(tm.blocks.size(), 0.0);
    for (core::BlockId b : tm.blocks.ids())
      for (core::TetId t : tm.blocks[b].tets)
        volume[b.index()] += std::abs(map.mesh.signedVolume6(t)) / 6.0;
    for (std::int32_t tag : p_.mesh.hexTag) hexesInBlock[static_cast<std::size_t>(tag)] += 1;
    size_.resize(p_.mesh.hexes.size());
    for (std::size_t h = 0; h < size_.size(); ++h) {
      const auto b = static_cast<std::size_t>(p_.mesh.hexTag[h]);
      size_[h] = std::cbrt(std::max(volume[b], 1e-300) / hexesInBlock[b]);
    }
  }

  [[nodiscard]] std::array<Vec3d, 8> cornersOf(std::size_t h) const {
    std::array<Vec3d, 8> c;
    for (std::size_t k = 0; k < 8; ++k) c[k] = x_[p_.mesh.hexes[h][k]];
    return c;
  }

  /// The 9 Jacobians of hex h divided by its reference size: one per corner (its three edges
  /// in local +x, +y, +z order) and the centre's (the principal axes / 4), the points at
  /// which the scaled Jacobian (quality.hpp) is measured.
  [[nodiscard]] std::array<std::array<Vec3d, 3>, 9> jacobians(std::size_t h) const {
    const std::array<Vec3d, 8> c = cornersOf(h);
    const double inv = 1.0 / size_[h];
    std::array<std::array<Vec3d, 3>, 9> j;
    for (std::size_t k = 0; k < 8; ++k)
      for (std::size_t i = 0; i < 3; ++i)
        j[k][i] = (c[static_cast<std::size_t>(kCornerFrames[k][i])] - c[k]) * inv;
    for (std::size_t a = 0; a < 3; ++a) {
      Vec3d axis(0, 0, 0);
      for (std::size_t k = 0; k < 8; ++k)
        axis += mesh::kHexCornerOffsets[k][a] ? c[k] : c[k] * -1.0;
      j[8][a] = axis * (0.25 * inv);
    }
    return j;
  }

  [[nodiscard]] double hexEnergy(std::size_t h, double eps) const {
    double e = 0;
    for (const auto& [a, b, d] : jacobians(h)) {
      const double det = core::tripleProduct(a, b, d);
      const double frob = core::dot(a, a) + core::dot(b, b) + core::dot(d, d);
      const double x = chi(det, eps);
      e += 0.5 * frob / (3.0 * std::cbrt(x * x)) + 0.5 * (det * det + 1.0) / (2.0 * x);
    }
    return e;
  }

  /// Smallest determinant of the normalised Jacobians over the mesh.
  [[nodiscard]] double minNormalizedDet() const {
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t h = 0; h < p_.mesh.hexes.size(); ++h)
      for (const auto& [a, b, d] : jacobians(h)) m = std::min(m, core::tripleProduct(a, b, d));
    return m;
  }

  /// ε follows the worst corner (Garanzha et al.'s rule): large while corners are inverted, so
  /// that the energy stays smooth, small once they are not, so that it keeps them so.
  static double epsilonFor(double minDet) {
    return minDet < 0 ? std::sqrt(1e-8 + 0.04 * minDet * minDet) : 1e-4;
  }

  [[nodiscard]] double vertexEnergy(std::uint32_t v, double eps) const {
    double e = 0;
    for (std::uint32_t i = offsets_[v]; i < offsets_[v] + count_[v]; ++i)
      e += hexEnergy(incident_[i], eps);
    return e;
  }

  [[nodiscard]] Vec3d project(std::uint32_t v, const Vec3d& p) const {
    switch (p_.constraint[v]) {
      case VertexConstraint::kFeatureNode:
        return x_[v];
      case VertexConstraint::kFeatureCurve:
        return features_.onCurve(p_.curve[v], p);
      case VertexConstraint::kSurface:
        return features_.onSurface(p_.surface[v], p);
      case VertexConstraint::kFree:
        break;
    }
    return p;
  }

  /// One projected gradient step with backtracking on the energy of v's hexes.
  void relax(std::uint32_t v, double eps) {
    if (p_.constraint[v] == VertexConstraint::kFeatureNode || count_[v] == 0) return;
    double h = 0;
    for (std::uint32_t i = offsets_[v]; i < offsets_[v] + count_[v]; ++i) h += size_[incident_[i]];
    h /= count_[v];
    const Vec3d start = x_[v];
    const double e0 = vertexEnergy(v, eps);
    Vec3d g(0, 0, 0);
    const double delta = 1e-5 * h;
    for (std::size_t a = 0; a < 3; ++a) {
      x_[v] = start;
      x_[v][a] += delta;
      const double ep = vertexEnergy(v, eps);
      x_[v][a] -= 2 * delta;
      const double em = vertexEnergy(v, eps);
      g[a] = (ep - em) / (2 * delta);
    }
    x_[v] = start;
    const double gn = std::sqrt(core::dot(g, g));
    if (!(gn > 0) || !std::isfinite(gn)) return;
    double step = 0.2 * h;
    for (int tries = 0; tries < 12; ++tries, step *= 0.5) {
      const Vec3d candidate = project(v, start - g * (step / gn));
      x_[v] = candidate;
      if (vertexEnergy(v, eps) < e0) return;
    }
    x_[v] = start;
  }

  [[nodiscard]] std::vector<double> qualities() const {
    std::vector<double> q(p_.mesh.hexes.size());
    for (std::size_t h = 0; h < q.size(); ++h) q[h] = scaledJacobian(cornersOf(h));
    return q;
  }

  /// Movable vertices of hexes below the threshold and of the hexes around those.
  [[nodiscard]] std::vector<std::uint32_t> activeVertices(const std::vector<double>& sj) const {
    std::vector<std::uint8_t> mark(x_.size(), 0);
    for (std::size_t h = 0; h < sj.size(); ++h) {
      if (sj[h] >= o_.goodScaledJacobian) continue;
      for (auto v : p_.mesh.hexes[h]) {
        for (std::uint32_t i = offsets_[v]; i < offsets_[v] + count_[v]; ++i)
          for (auto w : p_.mesh.hexes[incident_[i]]) mark[w] = 1;
      }
    }
    std::vector<std::uint32_t> out;
    for (std::uint32_t v = 0; v < mark.size(); ++v)
      if (mark[v] && p_.constraint[v] != VertexConstraint::kFeatureNode) out.push_back(v);
    return out;
  }

  static double minOf(const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
  }
  static std::size_t countNonPositive(const std::vector<double>& v) {
    return static_cast<std::size_t>(
        std::count_if(v.begin(), v.end(), [](double s) { return s <= 0; }));
  }

  PlacedHexMesh& p_;
  std::vector<Vec3d>& x_;
  ImproveOptions o_;
  std::vector<std::uint32_t> offsets_, incident_, count_;
  std::vector<double> size_;
  FeatureProjectors features_;
};

}  // namespace

ImproveReport improveHexMesh(PlacedHexMesh& placed, const mesh::SeamlessMap& map,
                             const tmesh::TMesh& tm, const ImproveOptions& options) {
  return Improver(placed, map, tm, options).run();
}

}  // namespace flexhex::hex
