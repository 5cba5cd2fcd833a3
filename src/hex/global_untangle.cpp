// Whole-mesh L-BFGS untangling and quality optimisation (see global_untangle.hpp).
#include "flexhex/hex/detail/global_untangle.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <string>

#include "flexhex/hex/detail/hex_energy.hpp"
#include "flexhex/hex/detail/lbfgs.hpp"
#include "flexhex/hex/detail/region_smoothing.hpp"
#include "flexhex/hex/quality.hpp"

namespace flexhex::hex {
namespace {

using core::Vec3d;
using Eigen::VectorXd;

/// ε once nothing is inverted: small against the determinant of a good corner (≈ 1), so the
/// energy is a barrier, large enough to keep χ away from underflow.
constexpr double kTinyEpsilon = 1e-10;

double chi(double d, double eps) {
  return 0.5 * (d + std::sqrt(d * d + 4 * eps * eps));
}

Vec3d block(const VectorXd& x, std::size_t i) {
  return {x[static_cast<Eigen::Index>(3 * i)], x[static_cast<Eigen::Index>(3 * i + 1)],
          x[static_cast<Eigen::Index>(3 * i + 2)]};
}

void setBlock(VectorXd& x, std::size_t i, const Vec3d& v) {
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

/// The vertices of the hexes whose scaled Jacobian is below `threshold`, grown by `rings`
/// layers of hexes (through shared vertices).
std::vector<std::uint8_t> regionAround(const PlacedHexMesh& p, const std::vector<double>& q,
                                       double threshold, int rings) {
  std::vector<std::uint8_t> mark(p.mesh.positions.size(), 0);
  for (std::size_t h = 0; h < q.size(); ++h)
    if (q[h] < threshold)
      for (auto v : p.mesh.hexes[h]) mark[v] = 1;
  for (int r = 0; r < rings; ++r) {
    std::vector<std::uint8_t> next = mark;
    for (const auto& hex : p.mesh.hexes) {
      bool touches = false;
      for (auto v : hex) touches = touches || mark[v];
      if (touches)
        for (auto v : hex) next[v] = 1;
    }
    mark.swap(next);
  }
  return mark;
}

/// Ordering of mesh states: fewer inverted hexes, then a larger minimum scaled Jacobian, then
/// a larger mean.
struct Score {
  std::size_t inverted = 0;
  double min = 0, mean = 0;

  static Score of(const std::vector<double>& q) {
    Score s;
    double sum = 0;
    s.min = q.empty() ? 0 : std::numeric_limits<double>::infinity();
    for (double v : q) {
      if (v <= 0) ++s.inverted;
      s.min = std::min(s.min, v);
      sum += v;
    }
    s.mean = q.empty() ? 0 : sum / static_cast<double>(q.size());
    return s;
  }
  /// A minimum within 1e-3 counts as equal, so that a negligible gain in the worst hex does
  /// not buy a loss in the mean.
  [[nodiscard]] bool betterThan(const Score& o) const {
    if (inverted != o.inverted) return inverted < o.inverted;
    if (std::abs(min - o.min) > 1e-3) return min > o.min;
    return mean > o.mean + 1e-9;
  }
};

/// Hexes inverted at the energy's points (normalised determinant ≤ 0 at one of them), and the
/// smallest determinant among them: the escape's measure of progress.
struct Inversion {
  std::vector<double> minDet;  ///< per hex
  std::size_t count = 0;
  double worst = std::numeric_limits<double>::infinity();

  [[nodiscard]] bool betterThan(const Inversion& o) const {
    return count != o.count ? count < o.count : worst > o.worst;
  }
};

Inversion inversionOf(const PlacedHexMesh& p, const std::vector<double>& sizes,
                      EnergyPoints points) {
  Inversion r;
  r.minDet = std::vector<double>(p.mesh.hexes.size(), 0.0);
  for (std::size_t h = 0; h < r.minDet.size(); ++h) {
    std::array<Vec3d, 8> c;
    bool movable = false;
    for (std::size_t k = 0; k < 8; ++k) {
      const auto v = p.mesh.hexes[h][k];
      c[k] = p.mesh.positions[v];
      movable = movable || p.constraint[v] != VertexConstraint::kFeatureNode;
    }
    // A hex with only fixed corners cannot change: left out, as in the energy.
    r.minDet[h] = movable ? hexMinNormalizedDet(c, sizes[h], points)
                          : std::numeric_limits<double>::infinity();
    r.worst = std::min(r.worst, r.minDet[h]);
    if (!(r.minDet[h] > 0)) ++r.count;
  }
  return r;
}

std::string shortNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

const char* stopName(LbfgsStop s) {
  switch (s) {
    case LbfgsStop::kConverged:
      return "converged";
    case LbfgsStop::kIterationCap:
      return "iteration cap";
    case LbfgsStop::kLineSearchFailed:
      return "no further descent";
    case LbfgsStop::kInadmissibleStart:
      return "inadmissible start";
  }
  return "?";
}

/// "hex 289 (SJ -0.0132; corners: 2 on curve 5, 2 on surface 4, …)" for the report.
std::string describeHex(const PlacedHexMesh& p, std::size_t h, double q) {
  std::map<std::string, int> kinds;
  for (auto v : p.mesh.hexes[h]) {
    switch (p.constraint[v]) {
      case VertexConstraint::kFeatureNode:
        ++kinds["fixed"];
        break;
      case VertexConstraint::kFeatureCurve:
        ++kinds["on curve " + std::to_string(p.curve[v].isValid() ? p.curve[v].index() : -1)];
        break;
      case VertexConstraint::kSurface:
        ++kinds[p.surface[v].isValid() ? "on surface " + std::to_string(p.surface[v].index())
                                       : std::string("on the boundary")];
        break;
      case VertexConstraint::kFree:
        ++kinds["free"];
        break;
    }
  }
  std::string s = "hex " + std::to_string(h) + " (SJ " + shortNumber(q) + "; corners:";
  for (const auto& [kind, n] : kinds) s += " " + std::to_string(n) + " " + kind + ",";
  s.back() = ')';
  return s;
}

/// Phase 1: ε continuation until no hex with a movable corner of `problem` is inverted (its own
/// count of ε updates, capped at maxEpsilonUpdates; L-BFGS iterations taken from `budget`).
/// Returns D⁻ at its end; x holds the variables.
double continuation(MeshProblem& problem, VectorXd& x, const ImproveOptions& o, int& budget,
                    ImproveReport& report, const std::string& label) {
  double dmin = problem.minDet();
  if (dmin > 0) return dmin;
  double eps = std::sqrt(1e-8 + 0.04 * dmin * dmin);
  int creeping = 0, updates = 0;
  for (;;) {
    if (updates >= o.maxEpsilonUpdates) {
      report.hitCap = true;
      report.notes.push_back(label + " stopped by the ε-update cap (" +
                             std::to_string(o.maxEpsilonUpdates) +
                             ") with smallest normalised determinant " + shortNumber(dmin));
      break;
    }
    if (budget <= 0) {
      report.hitCap = true;
      report.notes.push_back(label + " stopped by an iteration cap (" +
                             std::to_string(o.maxIterations) +
                             ", the whole budget --max-iterations)");
      break;
    }
    problem.setEpsilon(eps);
    LbfgsOptions lo;
    lo.maxIterations = std::min(o.untangleIterations, budget);
    lo.relativeTolerance = 1e-6;
    const LbfgsResult r = minimizeLbfgs(problem, x, lo);
    budget -= r.iterations;
    report.iterations += r.iterations;
    ++updates;
    ++report.epsilonUpdates;
    dmin = problem.minDet();
    report.phases.push_back(label + " ε=" + shortNumber(eps) + ": " + std::to_string(r.iterations) +
                            " it, " + stopName(r.stop) + ", D⁻ " + shortNumber(dmin));
    if (dmin > 0) break;
    // D⁻ creeping up to 0 from below over many updates: the hexes are being squeezed flat
    // (a corner whose feature constraints force its edges into a plane), not untangled.
    creeping = dmin > -1e-5 ? creeping + 1 : 0;
    if (creeping >= 10) {
      report.notes.push_back(label +
                             " gave up: the smallest normalised determinant tends to 0 from "
                             "below (" +
                             shortNumber(dmin) + " after " + std::to_string(updates) +
                             " ε updates), i.e. hexes are squeezed flat rather than untangled");
      break;
    }
    const double sigma = std::max(1 - r.energy / r.initialEnergy, 0.1);
    const double mu = (1 - sigma) * chi(dmin, eps);
    // The ε with χ(D⁻, ε) = μ: χ at the worst corner shrinks by (1 − σ) per update.
    // (Garanzha et al. write χ with ε² where ours has 4ε², hence no factor 2 here.)
    eps = dmin < mu ? std::sqrt(mu * (mu - dmin)) : kTinyEpsilon;
  }
  return dmin;
}

}  // namespace

void globalUntangle(PlacedHexMesh& placed, const FeatureProjectors& features,
                    const std::vector<double>& referenceSizes, const ImproveOptions& o,
                    ImproveReport& report, std::vector<double>& q) {
  const std::vector<double>& q0 = q;
  const EnergyPoints points =
      o.interiorPoints ? EnergyPoints::kLattice : EnergyPoints::kCornersAndCentre;
  const Score start = Score::of(q0);
  // Nothing to untangle and quality not wanted, or every hex already good: leave the mesh.
  if (start.inverted == 0 && (!o.optimizeQuality || start.min >= o.qualityThreshold)) return;
  // Phase 1 works on the inverted hexes and their surroundings only: with the whole quality
  // region in the energy, the inverted corners' share of it is too small for σ (the relative
  // energy decrease) to drive ε down.
  // Phase 2 takes every movable vertex on meshes of at most wholeMeshHexes hexes (the
  // optimum over the whole mesh is clearly better there), the region of poor hexes beyond.
  const bool whole = placed.mesh.hexes.size() <= o.wholeMeshHexes;
  auto qualityRegion = [&](const std::vector<double>& now) {
    return whole ? std::vector<std::uint8_t>(placed.mesh.positions.size(), 1)
                 : regionAround(placed, now, o.qualityThreshold, o.regionRings);
  };
  std::vector<std::uint8_t> region =
      start.inverted > 0 ? regionAround(placed, q0, 1e-12, o.regionRings) : qualityRegion(q0);
  std::unique_ptr<MeshProblem> problem =
      std::make_unique<MeshProblem>(placed, features, referenceSizes, region, points);
  if (problem->numVars() == 0) return;
  VectorXd x = problem->current();
  int budget = o.maxIterations;
  auto run = [&](int cap, double tolerance) {
    LbfgsOptions lo;
    lo.maxIterations = std::min(cap, budget);
    lo.relativeTolerance = tolerance;
    const LbfgsResult r = minimizeLbfgs(*problem, x, lo);
    budget -= r.iterations;
    report.iterations += r.iterations;
    return r;
  };
  auto capNote = [&](const std::string& phase, int cap) {
    report.hitCap = true;
    report.notes.push_back(phase + " stopped by an iteration cap (" + std::to_string(cap) +
                           (budget <= 0 ? ", the whole budget --max-iterations" : "") + ")");
  };

  // Phase 1 on the problem set up now; returns D⁻ at its end.
  auto untangle = [&](const std::string& label) {
    const double dmin = continuation(*problem, x, o, budget, report, label);
    problem->store(x);
    problem->updateQualities(q);
    return dmin;
  };
  double dmin = untangle("untangling");
  // Phase 1b, the local escape (only where phase 1 leaves hexes inverted, i.e. where the mesh
  // would be refused): re-initialise the inverted hexes' neighbourhood by Laplacian smoothing
  // (region_smoothing.hpp) and run the continuation on it alone, keeping a round only if it
  // leaves fewer hexes inverted (or as many, less deeply). Each round grows the region by
  // escapeRingStep rings. The escape has its own iteration allowance on top of the budget.
  if (!(dmin > 0) && o.escapeRounds > 0) {
    budget = std::max(budget, 0) + o.escapeIterations;
    Inversion now = inversionOf(placed, referenceSizes, points);
    for (int round = 0; round < o.escapeRounds && now.count > 0 && budget > 0; ++round) {
      const int rings = o.escapeRings + round * o.escapeRingStep;
      const std::vector<std::uint8_t> mark =
          regionAround(placed, now.minDet, std::numeric_limits<double>::min(), rings);
      const std::vector<Vec3d> saved = placed.mesh.positions;
      const std::vector<double> savedQ = q;
      const std::size_t moved = smoothRegion(placed, features, mark, o.escapeSmoothing);
      problem = std::make_unique<MeshProblem>(placed, features, referenceSizes, mark, points);
      x = problem->current();
      const std::string label = "escape " + std::to_string(round + 1);
      const double d = untangle(label);
      const Inversion after = inversionOf(placed, referenceSizes, points);
      const bool keep = after.betterThan(now);
      ++report.escapeRounds;
      report.phases.push_back(label + ": " + std::to_string(moved) + " vertices smoothed (" +
                              std::to_string(rings) + " rings), inverted " +
                              std::to_string(now.count) + " → " + std::to_string(after.count) +
                              (keep ? ", kept" : ", undone"));
      if (keep) {
        ++report.escapesKept;
        now = after;
        dmin = d;
      } else {
        placed.mesh.positions = saved;
        q = savedQ;
      }
    }
    if (now.count == 0) {
      dmin = now.worst;
    } else {
      report.notes.push_back("local escape: " + std::to_string(now.count) +
                             " hex(es) still inverted after " +
                             std::to_string(report.escapeRounds) + " round(s)");
    }
  }
  if (!(dmin > 0)) {
    int listed = 0;
    for (std::size_t h = 0; h < q.size() && listed < 3; ++h)
      if (q[h] <= 0) {
        report.notes.push_back("still inverted: " + describeHex(placed, h, q[h]));
        ++listed;
      }
  }
  if (!(dmin > 0) || !o.optimizeQuality) return;

  // Phase 2: barrier minimisation over the quality region, no hex may invert.
  if (start.inverted > 0) {
    region = qualityRegion(q);
    problem = std::make_unique<MeshProblem>(placed, features, referenceSizes, region, points);
    x = problem->current();
  }
  problem->setEpsilon(kTinyEpsilon);
  problem->setGuard(true);
  // Best state as full positions: the phases below work on different variable sets.
  std::vector<Vec3d> best = placed.mesh.positions;
  std::vector<double> bestQ = q;
  Score bestScore = Score::of(q);
  // One run from the best state on `region` (the problem set up for it). On a region (larger
  // meshes) a quality run that ends no better than the best state is run again from that
  // state with every variable on a spring (regionAnchor): without it the region's vertices
  // drift towards the energy's optimum, which the pinned vertices outside cannot follow, and a
  // hex on the region's edge ends worse than the worst hex before (2012_fandisk @ 10⁶: the
  // worst hex 0.399 → 0.843, one on the edge 0.659 → 0.363, so the run was lost). The max-min
  // runs on a region are anchored from the start (no retry): unanchored they were lost
  // the same way, and their regions grow with the minimum (at 10⁶ 1.5 s for nothing).
  auto qualityRun = [&](const std::string& name, const std::string& capName, bool retry) {
    LbfgsResult r = run(o.qualityIterations, 1e-6);
    problem->store(x);
    problem->updateQualities(q);
    Score s = Score::of(q);
    report.phases.push_back(name + ": " + std::to_string(r.iterations) + " it, " +
                            stopName(r.stop) + ", SJ min " + shortNumber(s.min) + " mean " +
                            shortNumber(s.mean));
    if (r.stop == LbfgsStop::kIterationCap) capNote(capName, o.qualityIterations);
    if (whole || !retry || !(o.regionAnchor > 0) || s.betterThan(bestScore) || budget <= 0)
      return s;
    placed.mesh.positions = best;
    q = bestQ;
    problem = std::make_unique<MeshProblem>(placed, features, referenceSizes, region, points);
    problem->anchor(o.regionAnchor);
    problem->setEpsilon(kTinyEpsilon);
    problem->setGuard(true);
    x = problem->current();
    r = run(o.qualityIterations, 1e-6);
    problem->store(x);
    problem->updateQualities(q);
    s = Score::of(q);
    ++report.anchoredRuns;
    report.phases.push_back(name + ", anchored: " + std::to_string(r.iterations) + " it, " +
                            stopName(r.stop) + ", SJ min " + shortNumber(s.min) + " mean " +
                            shortNumber(s.mean));
    if (r.stop == LbfgsStop::kIterationCap) capNote(capName + " (anchored)", o.qualityIterations);
    return s;
  };
  {
    const Score s = qualityRun("quality", "quality phase", true);
    if (s.betterThan(bestScore)) {
      bestScore = s;
      best = placed.mesh.positions;
      bestQ = q;
    }
  }

  // Phase 3 (max-min): the hexes near the worst get larger weights and the region around them
  // is minimised again, while that raises the minimum scaled Jacobian by 1e-3; keep the best.
  std::vector<double> weight(placed.mesh.hexes.size(), 1.0);
  placed.mesh.positions = best;
  q = bestQ;
  for (int round = 0; round < o.maxMinRounds && budget > 0; ++round) {
    const double tau = std::min(bestScore.min + 0.15, 0.9);
    for (std::size_t h = 0; h < q.size(); ++h)
      if (q[h] < tau) {
        const double r = (tau - q[h]) / tau;
        weight[h] *= 1 + 9 * r;
      }
    region = regionAround(placed, q, tau, 2);
    problem = std::make_unique<MeshProblem>(placed, features, referenceSizes, region, points);
    if (problem->numVars() == 0) break;
    problem->weights() = weight;
    const bool anchored = !whole && o.regionAnchor > 0;
    if (anchored) {
      problem->anchor(o.regionAnchor);
      ++report.anchoredRuns;
    }
    problem->setEpsilon(kTinyEpsilon);
    problem->setGuard(true);
    x = problem->current();
    const Score s =
        qualityRun("max-min " + std::to_string(round + 1) + (anchored ? ", anchored" : ""),
                   "max-min round " + std::to_string(round + 1), false);
    if (!s.betterThan(bestScore)) break;
    bestScore = s;
    best = placed.mesh.positions;
    bestQ = q;
  }
  placed.mesh.positions = best;
  q = bestQ;
}

void pushHexes(PlacedHexMesh& placed, const FeatureProjectors& features,
               const std::vector<double>& referenceSizes, const ImproveOptions& o,
               const std::vector<std::uint32_t>& hexes, ImproveReport& report) {
  const EnergyPoints points =
      o.interiorPoints ? EnergyPoints::kLattice : EnergyPoints::kCornersAndCentre;
  // The pushed hexes and regionRings rings around them (regionAround marks hexes below 0.5).
  std::vector<double> mark(placed.mesh.hexes.size(), 1.0);
  for (std::uint32_t h : hexes) mark[h] = 0;
  const std::vector<std::uint8_t> region = regionAround(placed, mark, 0.5, o.regionRings);
  MeshProblem problem(placed, features, referenceSizes, region, points);
  if (problem.numVars() == 0) return;
  problem.setDense(hexes);
  VectorXd x = problem.current();
  int budget = o.maxIterations;
  const double dmin = continuation(problem, x, o, budget, report, "dense untangling");
  problem.store(x);
  if (!(dmin > 0) || budget <= 0) return;
  // A barrier run at tiny ε with the guard: the continuation's last ε was larger, so the
  // hexes around can be poor; this keeps every point of every hex positive.
  problem.setEpsilon(kTinyEpsilon);
  problem.setGuard(true);
  LbfgsOptions lo;
  lo.maxIterations = std::min(o.qualityIterations, budget);
  lo.relativeTolerance = 1e-6;
  const LbfgsResult r = minimizeLbfgs(problem, x, lo);
  problem.store(x);
  report.iterations += r.iterations;
  report.phases.push_back("dense quality: " + std::to_string(r.iterations) + " it, " +
                          stopName(r.stop));
  if (r.stop == LbfgsStop::kIterationCap) {
    report.hitCap = true;
    report.notes.push_back("dense quality run stopped by an iteration cap (" +
                           std::to_string(lo.maxIterations) + ")");
  }
}

}  // namespace flexhex::hex
