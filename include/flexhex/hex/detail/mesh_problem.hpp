#pragma once
/// The global untangler's energy as an L-BFGS problem (global_untangle.hpp): the variables
/// are the movable vertices of a region, the energy is hex_energy.hpp's over every hex with a
/// movable corner (optionally weighted per hex, with a spring to the start, with a guard that
/// refuses any step inverting a hex that is not inverted, and with the 5×5×5 lattice on chosen
/// hexes), and a trial point is projected onto each vertex's feature (a retraction).
/// Internal to global_untangle.cpp.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "flexhex/hex/detail/hex_energy.hpp"
#include "flexhex/hex/detail/lbfgs.hpp"
#include "flexhex/hex/feature_projection.hpp"
#include "flexhex/hex/placement.hpp"
#include "flexhex/hex/quality.hpp"

namespace flexhex::hex::detail {

using core::Vec3d;
using Eigen::VectorXd;

/// ε once nothing is inverted: small against the determinant of a good corner (≈ 1), so the
/// energy is a barrier, large enough to keep χ away from underflow.
inline constexpr double kTinyEpsilon = 1e-10;

inline Vec3d block(const VectorXd& x, std::size_t i) {
  return {x[static_cast<Eigen::Index>(3 * i)], x[static_cast<Eigen::Index>(3 * i + 1)],
          x[static_cast<Eigen::Index>(3 * i + 2)]};
}

inline void setBlock(VectorXd& x, std::size_t i, const Vec3d& v) {
  for (std::size_t a = 0; a < 3; ++a) x[static_cast<Eigen::Index>(3 * i + a)] = v[a];
}

/// The energy over all hexes with a movable corner, as a function of the movable vertices.
class MeshProblem final : public LbfgsProblem {
 public:
  /// The variables are the movable vertices in `region` (one flag per vertex).
  MeshProblem(PlacedHexMesh& placed, const FeatureProjectors& features,
              const std::vector<double>& sizes, const std::vector<std::uint8_t>& region,
              EnergyPoints points)
      : p_(placed), features_(features), size_(sizes), points_(points) {
    const auto& hexes = p_.mesh.hexes;
    const std::size_t n = p_.mesh.positions.size();
    std::vector<std::uint8_t> used(n, 0);
    for (const auto& h : hexes)
      for (auto v : h) used[v] = 1;
    varOf_.assign(n, -1);
    for (std::uint32_t v = 0; v < n; ++v)
      if (used[v] && region[v] && p_.constraint[v] != VertexConstraint::kFeatureNode) {
        varOf_[v] = static_cast<std::int64_t>(vars_.size());
        vars_.push_back(v);
      }
    vertexSize_.assign(vars_.size(), std::numeric_limits<double>::infinity());
    for (std::uint32_t h = 0; h < hexes.size(); ++h) {
      bool movable = false;
      for (auto v : hexes[h])
        if (varOf_[v] >= 0) {
          movable = true;
          auto& s = vertexSize_[static_cast<std::size_t>(varOf_[v])];
          s = std::min(s, size_[h]);
        }
      if (movable) active_.push_back(h);
    }
    weight_.assign(hexes.size(), 1.0);
    positive_.assign(hexes.size(), 0);
    frame_.resize(vars_.size());
    hint_.assign(vars_.size(), SurfaceProjector::kNoHint);
    for (std::size_t i = 0; i < vars_.size(); ++i)
      (void)project(i, p_.mesh.positions[vars_[i]], frame_[i]);
    trialFrame_ = frame_;
    gradient_.resize(vars_.size());
    minDet_ = computeMinDet();
  }

  [[nodiscard]] std::size_t numVars() const { return vars_.size(); }

  [[nodiscard]] VectorXd current() const {
    VectorXd x(static_cast<Eigen::Index>(3 * vars_.size()));
    for (std::size_t i = 0; i < vars_.size(); ++i) setBlock(x, i, p_.mesh.positions[vars_[i]]);
    return x;
  }

  void store(const VectorXd& x) {
    for (std::size_t i = 0; i < vars_.size(); ++i) p_.mesh.positions[vars_[i]] = block(x, i);
  }

  void setEpsilon(double eps) { eps_ = eps; }
  /// From now on a step may not make a hex that is not inverted now inverted.
  void setGuard(bool on) {
    guard_ = on;
    for (std::uint32_t h : active_)
      positive_[h] = hexMinNormalizedDet(corners(h), size_[h], pointsOf(h)) > 0;
  }
  std::vector<double>& weights() { return weight_; }
  /// From now on these hexes' energy, D⁻ and guard use the 5×5×5 lattice (kDenseLattice).
  void setDense(const std::vector<std::uint32_t>& hexes) {
    dense_.assign(p_.mesh.hexes.size(), 0);
    for (std::uint32_t h : hexes) dense_[h] = 1;
    minDet_ = computeMinDet();
  }
  /// From now on the energy has a spring weight · |x − x_now|² / s² per variable (s: the
  /// smallest reference size of its hexes).
  void anchor(double weight) {
    anchorWeight_ = weight;
    anchor_.resize(vars_.size());
    for (std::size_t i = 0; i < vars_.size(); ++i) anchor_[i] = p_.mesh.positions[vars_[i]];
  }

  /// D⁻ at the last accepted point: the smallest normalised determinant over the hexes with a
  /// movable corner (+∞ if there are none).
  [[nodiscard]] double minDet() const { return minDet_; }

  [[nodiscard]] double computeMinDet() const {
    double m = std::numeric_limits<double>::infinity();
    for (std::uint32_t h : active_)
      m = std::min(m, hexMinNormalizedDet(corners(h), size_[h], pointsOf(h)));
    return m;
  }

  void retract(const VectorXd& x, const VectorXd& d, VectorXd& trial) override {
    for (std::size_t i = 0; i < vars_.size(); ++i) {
      const Vec3d step = block(d, i);
      if (step == Vec3d(0, 0, 0)) {
        setBlock(trial, i, block(x, i));
        trialFrame_[i] = frame_[i];
        continue;
      }
      setBlock(trial, i, project(i, block(x, i) + step, trialFrame_[i]));
    }
  }

  double evaluate(const VectorXd& trial, VectorXd& g) override {
    store(trial);
    std::fill(gradient_.begin(), gradient_.end(), Vec3d(0, 0, 0));
    double e = 0;
    double dmin = std::numeric_limits<double>::infinity();
    std::array<Vec3d, 8> hg;
    for (std::uint32_t h : active_) {
      double md = 0;
      const double eh = hexEnergy(corners(h), size_[h], eps_, &hg, &md, pointsOf(h));
      if (guard_ && positive_[h] && !(md > 0)) return std::numeric_limits<double>::infinity();
      dmin = std::min(dmin, md);
      const double w = weight_[h];
      e += w * eh;
      for (std::size_t k = 0; k < 8; ++k) {
        const std::int64_t i = varOf_[p_.mesh.hexes[h][k]];
        if (i >= 0) gradient_[static_cast<std::size_t>(i)] += hg[k] * w;
      }
    }
    if (!std::isfinite(e)) return std::numeric_limits<double>::infinity();
    trialMinDet_ = dmin;
    if (anchorWeight_ > 0)
      for (std::size_t i = 0; i < vars_.size(); ++i) {
        const Vec3d d = p_.mesh.positions[vars_[i]] - anchor_[i];
        const double k = anchorWeight_ / (vertexSize_[i] * vertexSize_[i]);
        e += k * core::dot(d, d);
        gradient_[i] += d * (2 * k);
      }
    for (std::size_t i = 0; i < vars_.size(); ++i)
      setBlock(g, i, tangential(vars_[i], gradient_[i], trialFrame_[i]));
    return e;
  }

  void accept() override {
    frame_ = trialFrame_;
    minDet_ = trialMinDet_;
  }

  void tangent(VectorXd& d) const override {
    for (std::size_t i = 0; i < vars_.size(); ++i)
      setBlock(d, i, tangential(vars_[i], block(d, i), frame_[i]));
  }

  /// No vertex moves by more than a quarter of its smallest hex's reference size: a longer
  /// step is not trusted (the projection onto a curved feature could jump).
  [[nodiscard]] double maxStep(const VectorXd& /*x*/, const VectorXd& d) const override {
    double t = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < vars_.size(); ++i) {
      const Vec3d s = block(d, i);
      const double len = std::sqrt(core::dot(s, s));
      if (len > 0) t = std::min(t, 0.25 * vertexSize_[i] / len);
    }
    return t;
  }

  /// Updates q (every hex's scaled Jacobian before this problem's moves) to the current
  /// positions: only the hexes with a movable corner can have changed.
  void updateQualities(std::vector<double>& q) const {
    for (std::uint32_t h : active_) q[h] = scaledJacobian(corners(h));
  }

 private:
  [[nodiscard]] EnergyPoints pointsOf(std::size_t h) const {
    return !dense_.empty() && dense_[h] ? EnergyPoints::kDenseLattice : points_;
  }

  [[nodiscard]] std::array<Vec3d, 8> corners(std::size_t h) const {
    std::array<Vec3d, 8> c;
    for (std::size_t k = 0; k < 8; ++k) c[k] = p_.mesh.positions[p_.mesh.hexes[h][k]];
    return c;
  }

  /// The nearest point of variable i's feature to p, and the feature's tangent (curve) or
  /// normal (surface) there. The nearest feature element of the last call is the next call's
  /// search hint: a vertex moves little per step, and the hint's distance prunes the search
  /// (the retraction was about 40% of the untangler's time without it).
  [[nodiscard]] Vec3d project(std::size_t i, const Vec3d& p, Vec3d& frame) {
    const std::uint32_t v = vars_[i];
    switch (p_.constraint[v]) {
      case VertexConstraint::kFeatureCurve:
        return features_.onCurve(p_.curve[v], p, &frame, &hint_[i]);
      case VertexConstraint::kSurface:
        return features_.onSurface(p_.surface[v], p, &frame, &hint_[i]);
      case VertexConstraint::kFeatureNode:
      case VertexConstraint::kFree:
        break;
    }
    return p;
  }

  /// The part of g in v's tangent space: along the curve's tangent, or in the surface's tangent
  /// plane. A curve without a projector (zero tangent) keeps the vertex where it is.
  [[nodiscard]] Vec3d tangential(std::uint32_t v, const Vec3d& g, const Vec3d& frame) const {
    switch (p_.constraint[v]) {
      case VertexConstraint::kFeatureCurve:
        return frame * core::dot(g, frame);
      case VertexConstraint::kSurface:
        return g - frame * core::dot(g, frame);
      case VertexConstraint::kFeatureNode:
        return Vec3d(0, 0, 0);
      case VertexConstraint::kFree:
        break;
    }
    return g;
  }

  PlacedHexMesh& p_;
  const FeatureProjectors& features_;
  const std::vector<double>& size_;
  EnergyPoints points_;
  std::vector<std::int64_t> varOf_;
  std::vector<std::uint32_t> vars_, active_;
  std::vector<double> vertexSize_, weight_;
  std::vector<std::uint8_t> positive_;
  std::vector<std::uint8_t> dense_;  ///< per hex: kDenseLattice (setDense); empty: none
  std::vector<Vec3d> frame_, trialFrame_, gradient_;
  std::vector<Vec3d> anchor_;  ///< per variable: where its spring holds it (anchor())
  double anchorWeight_ = 0;
  std::vector<std::size_t> hint_;  ///< per variable: its last nearest feature element
  double eps_ = kTinyEpsilon;
  bool guard_ = false;
  double minDet_ = 0, trialMinDet_ = 0;
};

}  // namespace flexhex::hex::detail
