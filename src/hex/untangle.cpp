// Untangling and smoothing with feature projection (see untangle.hpp for the energy): the
// driver, and the local Gauss–Seidel minimiser (the global one is in global_untangle.cpp).
#include "flexhex/hex/untangle.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/hex/detail/global_untangle.hpp"
#include "flexhex/hex/detail/hex_energy.hpp"
#include "flexhex/hex/feature_projection.hpp"
#include "flexhex/hex/quality.hpp"

namespace flexhex::hex {
namespace {

using core::Vec3d;

class Improver {
 public:
  Improver(PlacedHexMesh& placed, const FeatureProjectors& features,
           const std::vector<double>& sizes, const ImproveOptions& o)
      : p_(placed), x_(placed.mesh.positions), o_(o), size_(sizes), features_(features) {
    buildAdjacency();
  }

  void run(ImproveReport& r) {
    std::vector<double> sj = qualities();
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
      if (sweep + 1 == o_.maxSweeps) {
        r.hitCap = true;
        r.notes.push_back("Gauss–Seidel stopped by the sweep cap (" + std::to_string(o_.maxSweeps) +
                          ")");
      }
    }
    x_ = best;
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

  [[nodiscard]] std::array<Vec3d, 8> cornersOf(std::size_t h) const {
    std::array<Vec3d, 8> c;
    for (std::size_t k = 0; k < 8; ++k) c[k] = x_[p_.mesh.hexes[h][k]];
    return c;
  }

  [[nodiscard]] double energyOf(std::size_t h, double eps,
                                std::array<Vec3d, 8>* gradient = nullptr) const {
    return hexEnergy(cornersOf(h), size_[h], eps, gradient, nullptr, points());
  }

  [[nodiscard]] EnergyPoints points() const {
    return o_.interiorPoints ? EnergyPoints::kLattice : EnergyPoints::kCornersAndCentre;
  }

  /// Smallest determinant of the normalised Jacobians over the mesh.
  [[nodiscard]] double minNormalizedDet() const {
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t h = 0; h < p_.mesh.hexes.size(); ++h)
      m = std::min(m, hexMinNormalizedDet(cornersOf(h), size_[h], points()));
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
      e += energyOf(incident_[i], eps);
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
    double e0 = 0;
    Vec3d g(0, 0, 0);
    std::array<Vec3d, 8> hexGradient;
    for (std::uint32_t i = offsets_[v]; i < offsets_[v] + count_[v]; ++i) {
      const std::uint32_t hex = incident_[i];
      e0 += energyOf(hex, eps, &hexGradient);
      for (std::size_t k = 0; k < 8; ++k)
        if (p_.mesh.hexes[hex][k] == v) g += hexGradient[k];
    }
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

 public:
  static double minOf(const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
  }
  static std::size_t countNonPositive(const std::vector<double>& v) {
    return static_cast<std::size_t>(
        std::count_if(v.begin(), v.end(), [](double s) { return s <= 0; }));
  }

 private:
  PlacedHexMesh& p_;
  std::vector<Vec3d>& x_;
  ImproveOptions o_;
  std::vector<std::uint32_t> offsets_, incident_, count_;
  const std::vector<double>& size_;
  const FeatureProjectors& features_;
};

std::vector<double> qualitiesOf(const PlacedHexMesh& p) {
  std::vector<double> q(p.mesh.hexes.size());
  for (std::size_t h = 0; h < q.size(); ++h) {
    std::array<Vec3d, 8> c;
    for (std::size_t k = 0; k < 8; ++k) c[k] = p.mesh.positions[p.mesh.hexes[h][k]];
    q[h] = scaledJacobian(c);
  }
  return q;
}

double meanOf(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

}  // namespace

const char* untangleMethodName(UntangleMethod m) {
  return m == UntangleMethod::kGlobal ? "global" : "local";
}

ImproveReport improveHexMesh(PlacedHexMesh& placed, const mesh::SeamlessMap& map,
                             const tmesh::TMesh& tm, const ImproveOptions& options) {
  return improveHexMesh(placed, map, tm, options, qualitiesOf(placed));
}

ImproveReport improveHexMesh(PlacedHexMesh& placed, const mesh::SeamlessMap& map,
                             const tmesh::TMesh& tm, const ImproveOptions& options,
                             std::vector<double> startQualities) {
  core::Stopwatch clock;
  ImproveReport r;
  r.method = options.method;
  core::require(startQualities.size() == placed.mesh.hexes.size(),
                "improveHexMesh: one start quality per hex expected");
  const std::vector<Vec3d> start = placed.mesh.positions;
  std::vector<double> sj = std::move(startQualities);
  const std::vector<double> startSj = sj;
  r.minScaledJacobianBefore = Improver::minOf(sj);
  r.meanScaledJacobianBefore = meanOf(sj);
  r.invertedBefore = Improver::countNonPositive(sj);
  for (std::size_t v = 0; v < placed.mesh.positions.size(); ++v)
    if (placed.constraint[v] != VertexConstraint::kFeatureNode) ++r.movableVertices;
  const FeatureProjectors features(map, tm);
  const std::vector<double> sizes = hexReferenceSizes(placed, map, tm);
  if (options.method == UntangleMethod::kGlobal) {
    globalUntangle(placed, features, sizes, options, r, sj);
    // The Gauss–Seidel pass as a polish where the global result is valid but still has poor
    // hexes (not where hexes stay inverted: there it has never helped, and is slow): it
    // works on them alone and keeps its best state, so it can only help (on
    // 2012_ellipsoid-c @ 10⁴ the global phases end at min SJ 0.20, Gauss–Seidel alone at 0.30).
    const double worst = Improver::minOf(sj);
    if (options.polishLocally && worst > 0 && worst < options.goodScaledJacobian) {
      Improver(placed, features, sizes, options).run(r);
      sj = qualitiesOf(placed);
    }
  } else {
    Improver(placed, features, sizes, options).run(r);
    sj = qualitiesOf(placed);
  }
  // Never return a worse mesh than the placement (fewer inverted hexes, then a larger minimum).
  const auto inverted = Improver::countNonPositive(sj);
  if (inverted > r.invertedBefore ||
      (inverted == r.invertedBefore && Improver::minOf(sj) < r.minScaledJacobianBefore)) {
    placed.mesh.positions = start;
    sj = startSj;
    r.notes.push_back("no improvement on the placement: kept it");
  }
  r.minScaledJacobianAfter = Improver::minOf(sj);
  r.meanScaledJacobianAfter = meanOf(sj);
  r.invertedAfter = Improver::countNonPositive(sj);
  for (std::size_t h = 0; h < sj.size(); ++h) {
    if (sj[h] > 0) continue;
    bool fixed = true;
    for (auto v : placed.mesh.hexes[h])
      fixed = fixed && placed.constraint[v] == VertexConstraint::kFeatureNode;
    if (fixed) ++r.unrepairable;
  }
  r.scaledJacobians = std::move(sj);
  r.seconds = clock.seconds();
  return r;
}

ImproveReport untangleDensely(PlacedHexMesh& placed, const mesh::SeamlessMap& map,
                              const tmesh::TMesh& tm, const ImproveOptions& options,
                              const std::vector<std::uint32_t>& hexes) {
  core::Stopwatch clock;
  ImproveReport r;
  r.method = options.method;
  const FeatureProjectors features(map, tm);
  const std::vector<double> sizes = hexReferenceSizes(placed, map, tm);
  pushHexes(placed, features, sizes, options, hexes, r);
  r.scaledJacobians = qualitiesOf(placed);
  r.minScaledJacobianAfter = Improver::minOf(r.scaledJacobians);
  r.meanScaledJacobianAfter = meanOf(r.scaledJacobians);
  r.invertedAfter = Improver::countNonPositive(r.scaledJacobians);
  r.seconds = clock.seconds();
  return r;
}

}  // namespace flexhex::hex
