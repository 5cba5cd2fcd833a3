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
#include "flexhex/hex/detail/mesh_problem.hpp"
#include "flexhex/hex/detail/region_smoothing.hpp"
#include "flexhex/hex/quality.hpp"

namespace flexhex::hex {
namespace {

using core::Vec3d;
using detail::kTinyEpsilon;
using detail::MeshProblem;
using Eigen::VectorXd;

double chi(double d, double eps) {
  return 0.5 * (d + std::sqrt(d * d + 4 * eps * eps));
}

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

/// The L-BFGS iterations allowed in all: --max-iterations, plus the escape's allowance once it
/// ran; and how the notes name that budget.
int budgetTotal(const ImproveOptions& o, const ImproveReport& report) {
  return o.maxIterations + (report.escapeRounds > 0 ? o.escapeIterations : 0);
}

std::string budgetName(const ImproveReport& report) {
  return report.escapeRounds > 0 ? "the whole budget --max-iterations and the escape's"
                                 : "the whole budget --max-iterations";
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
                             std::to_string(budgetTotal(o, report)) + ", " + budgetName(report) +
                             ")");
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
                           (budget <= 0 ? std::string(", ") + budgetName(report) : "") + ")");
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
      ++report.escapeRounds;
      const double d = untangle(label);
      const Inversion after = inversionOf(placed, referenceSizes, points);
      const bool keep = after.betterThan(now);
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
