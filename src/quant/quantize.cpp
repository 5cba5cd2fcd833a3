#include "flexhex/quant/quantize.hpp"

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/core/format.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/quant/apriori_constraints.hpp"
#include "flexhex/quant/cluster_branches.hpp"
#include "flexhex/quant/dihedral_rule.hpp"
#include "flexhex/quant/feature_corner_rule.hpp"
#include "flexhex/quant/feature_objective.hpp"
#include "flexhex/quant/flexible_checks.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"
#include "flexhex/quant/multi_edge.hpp"
#include "flexhex/quant/quantize_limits.hpp"
#include "flexhex/quant/structure_check.hpp"
#include "flexhex/quant/target_jitter.hpp"
#include "flexhex/quant/topology.hpp"
#include "flexhex/solve/auto_solver.hpp"
#include "flexhex/solve/solver.hpp"

namespace flexhex::quant {
namespace {

using core::Error;
using core::ErrorCode;

solve::LinearRow toRow(const Constraint& c) {
  solve::LinearRow row;
  for (const ArcTerm& t : c.terms) row.terms.push_back({t.arc.index(), t.coeff});
  row.sense =
      c.sense == ConstraintSense::kEqual ? solve::RowSense::kEqual : solve::RowSense::kGreaterEqual;
  row.rhs = c.rhs;
  return row;
}

std::unique_ptr<solve::Solver> makeSolver(const QuantizeOptions& options) {
  switch (options.solver) {
    case SolverKind::kAuto: {
      solve::AutoOptions a;
      a.exactSeconds = options.autoExactSeconds;
      a.exact = options.exact;
      a.isp = options.isp;
      return solve::makeAutoSolver(a);
    }
    case SolverKind::kIsp:
      return solve::makeIspSolver(options.isp);
    case SolverKind::kExact:
      return solve::makeExactSolver(options.exact);
    case SolverKind::kBrute:
      return solve::makeBruteForceSolver();
  }
  throw Error(ErrorCode::kInvalidArgument, "unknown solver");
}

}  // namespace

ArcLengths targetLengths(const tmesh::TMesh& tm, double targetHexes, double* scaleOut) {
  if (!std::isfinite(targetHexes) || !(targetHexes > 0))
    throw Error(ErrorCode::kInvalidArgument, "the target hex count must be finite and positive");
  core::Rational volume = 0;
  for (const tmesh::Block& b : tm.blocks) {
    const core::Vec3Q e = b.boxMax - b.boxMin;
    volume += e[0] * e[1] * e[2];
  }
  const double scale = std::cbrt(targetHexes / volume.get_d());
  if (scaleOut != nullptr) *scaleOut = scale;
  ArcLengths ell;
  ell.reserve(tm.arcs.size());
  for (const tmesh::Arc& a : tm.arcs) ell.push_back(a.length.get_d() * scale);
  return ell;
}

namespace {

/// The structure checks of the lazy loop on q, in their order: the paper's (§4), then ours
/// (vertex and geometry rules) only on solutions the paper's accept — their violations often
/// vanish once those are resolved, and a row once added is never removed.
std::vector<StructureViolation> findViolations(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                                               const CriticalEntities& entities,
                                               const ObjectAngles& angles,
                                               const QuantizeOptions& options,
                                               const Quantization& q) {
  const IntegerGridGraph graph(tm, q, 2);
  std::vector<StructureViolation> found = findSeparationViolations(tm, entities, graph);
  for (StructureViolation& v : findCollapsedSurfaces(tm, entities, q))
    found.push_back(std::move(v));
  for (StructureViolation& v : findTopologyViolations(map, tm, graph))
    found.push_back(std::move(v));
  if (options.mode != SingularityMode::kFixed) {
    for (StructureViolation& v :
         findIndexViolations(tm, graph, options.indexLow, options.indexHigh))
      found.push_back(std::move(v));
  }
  for (StructureViolation& v : findMultiEdgeViolations(tm, graph)) found.push_back(std::move(v));
  if (options.vertexRule && found.empty()) {
    for (StructureViolation& v : findVertexViolations(tm, graph, angles))
      found.push_back(std::move(v));
  }
  if (options.geometryRules && found.empty()) {
    for (StructureViolation& v : findDihedralViolations(tm, graph, angles))
      found.push_back(std::move(v));
    for (StructureViolation& v :
         findStraightFeatureCorners(map, tm, graph, options.refinableLayout))
      found.push_back(std::move(v));
  }
  if (options.mode == SingularityMode::kPadded) {
    for (StructureViolation& v : findPaddingViolations(tm, graph)) found.push_back(std::move(v));
  }
  return found;
}

/// The rows of `lazy` (indices) that one lazy iteration added to split one out-of-bounds
/// cluster, and the size of `lazy` after that iteration.
struct ClusterGroup {
  std::vector<std::size_t> rows;
  std::size_t iterationStart = 0, iterationEnd = 0;
  int index = 0;            ///< the cluster's index sum
  std::vector<ArcId> arcs;  ///< its member arcs
};
using ClusterGroups = std::vector<ClusterGroup>;

QuantizationResult quantizeOnce(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                                const QuantizeOptions& options, std::vector<Constraint>& lazy,
                                ClusterGroups* clusterGroups = nullptr);

/// Whether r beats best: a lower objective, or with fewerHexes (coarsest mode) fewer hexes
/// first. The tolerance keeps a re-run that only reproduces best from counting as better.
bool better(const QuantizationResult& r, const QuantizationResult& best, bool fewerHexes) {
  if (fewerHexes && r.hexes != best.hexes) return r.hexes < best.hexes;
  return r.objective < best.objective - 1e-9 * std::max(1.0, std::abs(best.objective));
}

/// A further loop's result r (a cluster branch, the arc candidate): its solver and check time
/// and iterations are added to best's, and r replaces best if it beats it and options.accept
/// (if set: the verifier in coarsest mode) takes it — a result the verifier rejects must not
/// displace one it might accept. The replacement keeps best's accumulated bookkeeping.
bool adoptIfBetter(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                   const QuantizeOptions& options, bool fewerHexes, QuantizationResult& r,
                   QuantizationResult& best) {
  best.solveSeconds += r.solveSeconds;
  best.checkSeconds += r.checkSeconds;
  best.lazyIterations += r.lazyIterations;
  if (!better(r, best, fewerHexes) || (options.accept && !options.accept(map, tm, r.q)))
    return false;
  r.solveSeconds = best.solveSeconds;
  r.checkSeconds = best.checkSeconds;
  r.lazyIterations = best.lazyIterations;
  r.objectiveBeforeRelax = best.objectiveBeforeRelax;
  r.relaxTrials = best.relaxTrials;
  r.relaxDropped = best.relaxDropped;
  r.clusterBranches = best.clusterBranches;
  r.clusterBranchesKept = best.clusterBranchesKept;
  r.arcCandidateRun = best.arcCandidateRun;
  r.arcCandidateTaken = best.arcCandidateTaken;
  best = std::move(r);
  return true;
}

/// Cluster branches (QuantizeOptions::clusterBranches): the other side of the index rule's
/// disjunction. An out-of-bounds cluster becomes valid by splitting (the rows of its group)
/// or by merging in a further singularity (cluster_branches.hpp). A branch re-runs the loop
/// from the rows that were there before the cluster was split, with the cluster kept merged
/// (Σ q = 0 over its rows' supports) and one extension row, and is kept if it beats `best`.
/// Every check still runs in a branch, so its result is as valid as the loop's (and must pass
/// options.accept if set); a branch whose rows become infeasible (the extension cannot repair
/// the cluster) is discarded.
void branchClusters(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                    const QuantizeOptions& options, bool fewerHexes, const core::Stopwatch& total,
                    const ClusterGroups& groups, QuantizationResult& best,
                    std::vector<Constraint>& lazy) {
  const std::vector<Constraint> base = lazy;
  int tried = 0, kept = 0;
  core::reportIteration(
      options.progress, "quantize",
      "cluster branches: " + std::to_string(groups.size()) + " cluster(s) split by the index rule",
      total.seconds());
  // Oldest first: the rows of the first iterations answer the solutions furthest from the end.
  for (std::size_t gi = 0; gi < groups.size() && tried < options.clusterBranches; ++gi) {
    const ClusterGroup& group = groups[gi];
    const std::vector<Constraint> extensions =
        clusterExtensions(tm, group.index, group.arcs, options.indexLow, options.indexHigh);
    if (extensions.empty()) continue;
    std::vector<std::uint8_t> inGroup(base.size(), 0);
    std::set<std::uint32_t> mergedArcs;
    for (std::size_t k : group.rows) {
      inGroup[k] = 1;
      for (const ArcTerm& t : base[k].terms) mergedArcs.insert(t.arc.index());
    }
    // The rows before the split, less any that keeping the cluster merged contradicts
    // (support inside the merged arcs); the later rows answered solutions with the cluster
    // split and often contradict it. Dropping rows never admits an invalid layout: the loop
    // ends only when every check passes.
    std::vector<Constraint> start;
    for (std::size_t k = 0; k < group.iterationStart; ++k) {
      bool inside = true;
      for (const ArcTerm& t : base[k].terms) inside = inside && mergedArcs.contains(t.arc.index());
      if (!inGroup[k] && !inside) start.push_back(base[k]);
    }
    std::vector<ArcTerm> merged;
    for (std::uint32_t a : mergedArcs) merged.push_back({ArcId(a), 1});
    start.push_back(makeConstraint(std::move(merged), ConstraintSense::kEqual, 0,
                                   ConstraintKind::kSingularIndex));
    for (const Constraint& extension : extensions) {
      if (tried >= options.clusterBranches) break;
      ++tried;
      std::vector<Constraint> rows = start;
      rows.push_back(extension);
      QuantizeOptions o = options;
      o.timeLimitSeconds = std::max(1.0, options.timeLimitSeconds - total.seconds());
      const std::string label = "cluster branch " + std::to_string(tried) + " (index " +
                                std::to_string(group.index) + "): ";
      try {
        QuantizationResult r = quantizeOnce(map, tm, o, rows);
        core::reportIteration(options.progress, "quantize",
                              label + std::to_string(r.hexes) + " hexes, objective " +
                                  core::formatNumber(r.objective) + " (best " +
                                  std::to_string(best.hexes) + ", " +
                                  core::formatNumber(best.objective) + ")",
                              total.seconds());
        if (adoptIfBetter(map, tm, options, fewerHexes, r, best)) {
          lazy = std::move(rows);
          ++kept;
        }
      } catch (const Error& e) {
        if (e.code() == ErrorCode::kInvalidArgument) throw;
        core::reportIteration(options.progress, "quantize", label + "discarded (" + e.what() + ")",
                              total.seconds());
      }
    }
  }
  best.clusterBranches = tried;
  best.clusterBranchesKept = kept;
}

/// Arc candidate (QuantizeOptions::arcCandidate): the arc objective's loop, scored on the
/// feature objective; it replaces `best` (a feature-objective result) if it is better there.
/// Its result passed every check of its own loop, so the choice never admits an invalid
/// layout. A candidate whose loop throws (e.g. does not converge) is ignored.
void tryArcCandidate(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                     const QuantizeOptions& options, bool fewerHexes, const core::Stopwatch& total,
                     QuantizationResult& best) {
  QuantizeOptions o = options;
  o.objective = ObjectiveKind::kArc;
  o.relaxTrials = 0;  // the candidate is a second opinion, not a second search
  o.timeLimitSeconds = std::max(1.0, options.timeLimitSeconds - total.seconds());
  best.arcCandidateRun = true;
  try {
    std::vector<Constraint> rows;
    ClusterGroups groups;
    QuantizationResult r = quantizeOnce(map, tm, o, rows, &groups);
    if (o.clusterBranches > 0) branchClusters(map, tm, o, fewerHexes, total, groups, r, rows);
    r.objective = r.featureObjective;  // compared, and reported, in the feature objective
    core::reportIteration(options.progress, "quantize",
                          "arc candidate: " + std::to_string(r.hexes) +
                              " hexes, feature objective " + core::formatNumber(r.objective) +
                              " (best " + std::to_string(best.hexes) + ", " +
                              core::formatNumber(best.objective) + ")",
                          total.seconds());
    // Branches tried in the candidate's loop count with the others, taken or not.
    const int branches = r.clusterBranches, branchesKept = r.clusterBranchesKept;
    if (adoptIfBetter(map, tm, options, fewerHexes, r, best)) best.arcCandidateTaken = true;
    best.clusterBranches += branches;
    best.clusterBranchesKept += branchesKept;
  } catch (const Error& e) {
    if (e.code() == ErrorCode::kInvalidArgument) throw;
    core::reportIteration(options.progress, "quantize",
                          std::string("arc candidate: discarded (") + e.what() + ")",
                          total.seconds());
  }
}

/// The lazy loop, then options.clusterBranches cluster branches and options.relaxTrials
/// drop-and-rerun trials (QuantizeOptions::relaxTrials). A trial or branch that throws (e.g.
/// does not converge) is discarded. fewerHexes: branches compare hexes first (coarsest mode).
QuantizationResult quantizeRelaxed(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                                   const QuantizeOptions& options, bool fewerHexes = false) {
  core::Stopwatch total;
  std::vector<Constraint> lazy;
  ClusterGroups groups;
  QuantizationResult best = quantizeOnce(map, tm, options, lazy, &groups);
  best.objectiveBeforeRelax = best.objective;
  if (options.clusterBranches > 0)
    branchClusters(map, tm, options, fewerHexes, total, groups, best, lazy);
  const int branches = best.clusterBranches, branchesKept = best.clusterBranchesKept;
  int trials = 0, dropped = 0;
  double solveSeconds = best.solveSeconds, checkSeconds = best.checkSeconds;
  int iterations = best.lazyIterations;
  // Newest first: index k counts from the end, so that a kept drop (which replaces `lazy`)
  // still leaves the untried older rows in front.
  for (std::size_t k = lazy.size(); k-- > 0 && trials < options.relaxTrials;) {
    if (k >= lazy.size()) continue;
    ++trials;
    std::vector<Constraint> trial = lazy;
    trial.erase(trial.begin() + static_cast<std::ptrdiff_t>(k));
    QuantizeOptions o = options;
    o.timeLimitSeconds = std::max(1.0, options.timeLimitSeconds - total.seconds());
    try {
      QuantizationResult r = quantizeOnce(map, tm, o, trial);
      core::reportIteration(options.progress, "quantize",
                            "relax trial " + std::to_string(trials) + ": objective " +
                                core::formatNumber(r.objective) + " (best " +
                                core::formatNumber(best.objective) + ")",
                            total.seconds());
      solveSeconds += r.solveSeconds;
      checkSeconds += r.checkSeconds;
      iterations += r.lazyIterations;
      // In coarsest mode (fewerHexes) a drop must give fewer hexes (or as many at a lower
      // objective) that the verifier accepts, as a cluster branch must; a lower objective
      // alone could trade the coarsest layout for a finer one.
      if (better(r, best, fewerHexes) && (!options.accept || options.accept(map, tm, r.q))) {
        r.objectiveBeforeRelax = best.objectiveBeforeRelax;
        best = std::move(r);
        // Rows the re-run added go to the end; the older rows keep their positions below k.
        lazy = std::move(trial);
        ++dropped;
      }
    } catch (const Error& e) {
      if (e.code() == ErrorCode::kInvalidArgument) throw;
    }
  }
  best.relaxTrials = trials;
  best.relaxDropped = dropped;
  best.clusterBranches = branches;
  best.clusterBranchesKept = branchesKept;
  best.solveSeconds = solveSeconds;
  best.checkSeconds = checkSeconds;
  best.lazyIterations = iterations;
  if (options.objective == ObjectiveKind::kFeature && options.arcCandidate)
    tryArcCandidate(map, tm, options, fewerHexes, total, best);
  best.seconds = total.seconds();
  return best;
}

/// Coarsest restarts (QuantizeOptions::coarsestRestarts): arc-objective loops with jittered
/// targets; one replaces `best` only with strictly fewer hexes that options.accept takes, so
/// the sweep's result stays unless a restart finds a coarser layout that passes every check
/// and the verifier. A restart that throws is ignored; none runs once best has one hex.
void restartCoarsest(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                     const QuantizeOptions& options, const core::Stopwatch& total,
                     QuantizationResult& best, double& solveSeconds, double& checkSeconds) {
  // Default: flexible mode only — in fixed and padded mode the restarts changed no count on
  // the 47 samples and nearly doubled the CPU (docs/results/coarsest.md).
  const int restarts = options.coarsestRestarts >= 0                ? options.coarsestRestarts
                       : options.mode == SingularityMode::kFlexible ? kCoarsestRestarts
                                                                    : 0;
  int run = 0;
  std::uint64_t taken = 0;
  // A verified layout has at least one hex: nothing below one to look for.
  for (int k = 1; k <= restarts && best.hexes > 1; ++k) {
    for (double target : kCoarsestRestartTargets) {
      QuantizeOptions o = options;
      o.coarsest = false;
      o.targetHexes = target;
      o.objective = ObjectiveKind::kArc;
      o.targetJitter = static_cast<std::uint64_t>(k);
      o.relaxTrials = 0;
      o.clusterBranches = 0;
      o.arcCandidate = false;
      o.progress = {};
      o.timeLimitSeconds = std::max(1.0, options.timeLimitSeconds - total.seconds());
      ++run;
      try {
        QuantizationResult r = quantizeRelaxed(map, tm, o, true);
        solveSeconds += r.solveSeconds;
        checkSeconds += r.checkSeconds;
        const bool fewer = r.hexes < best.hexes;
        const bool accepted = fewer && (!options.accept || options.accept(map, tm, r.q));
        core::reportIteration(options.progress, "quantize",
                              "restart " + std::to_string(k) + " (target " +
                                  core::formatNumber(target) + "): " + std::to_string(r.hexes) +
                                  " hexes" +
                                  (fewer && !accepted ? " (not accepted by the verifier)" : ""),
                              total.seconds());
        if (!accepted) continue;
        // Reported in the objective asked for, at the true targets (the rows are the loop's).
        if (options.objective == ObjectiveKind::kFeature) r.objective = r.featureObjective;
        best = std::move(r);
        taken = o.targetJitter;
      } catch (const Error& e) {
        if (e.code() == ErrorCode::kInvalidArgument) throw;
      }
    }
  }
  best.coarsestRestarts = run;
  best.coarsestRestartTaken = taken;
}

/// Coarsest mode: the fewest accepted hexes over kCoarsestTargets (ties: the larger target).
/// A target whose run throws is skipped; if none succeeds, the first error is rethrown.
QuantizationResult quantizeCoarsest(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                                    const QuantizeOptions& options) {
  core::Stopwatch total;
  std::optional<QuantizationResult> best;
  std::optional<Error> firstError;
  std::vector<std::pair<double, long long>> runs;
  double solveSeconds = 0, checkSeconds = 0;
  for (double target : kCoarsestTargets) {
    QuantizeOptions o = options;
    o.coarsest = false;
    o.targetHexes = target;
    if (o.clusterBranches < 0) o.clusterBranches = kCoarsestClusterBranches;
    o.timeLimitSeconds = std::max(1.0, options.timeLimitSeconds - total.seconds());
    if (options.progress) {
      // The same events, said to belong to this target.
      o.progress = [&options, target](const core::ProgressEvent& e) {
        const std::string detail =
            "target " + core::formatNumber(target) + ", " + std::string(e.detail);
        core::ProgressEvent labelled = e;
        labelled.detail = detail;
        options.progress(labelled);
      };
    }
    try {
      // Each target runs on its own: starting a run with the lazy rows of the runs before
      // (valid structure rows for every target) was tried and cuts iterations, but changes the
      // lazy path and so the result, for better and worse (s05c_cube_sphere flexible 2 → 3,
      // femur-shell1 13 → 6); independent runs keep each count equal to `--target T`'s.
      QuantizationResult r = quantizeRelaxed(map, tm, o, true);
      solveSeconds += r.solveSeconds;
      checkSeconds += r.checkSeconds;
      const bool accepted = !options.accept || options.accept(map, tm, r.q);
      runs.push_back({target, accepted ? r.hexes : -1});
      core::reportIteration(options.progress, "quantize",
                            "target " + core::formatNumber(target) + ": " +
                                std::to_string(r.hexes) + " hexes" +
                                (accepted ? "" : " (not accepted by the verifier)"),
                            total.seconds());
      if (accepted && (!best || r.hexes < best->hexes)) best = std::move(r);
    } catch (const Error& e) {
      if (e.code() == ErrorCode::kInvalidArgument) throw;  // bad options: same for every target
      runs.push_back({target, -1});
      if (!firstError) firstError = e;
    }
  }
  if (!best) {
    if (firstError) throw *firstError;
    throw Error(ErrorCode::kInvalidStructure,
                "coarsest: no target gave a quantization that passes verification");
  }
  restartCoarsest(map, tm, options, total, *best, solveSeconds, checkSeconds);
  best->coarsestRuns = std::move(runs);
  best->solveSeconds = solveSeconds;
  best->checkSeconds = checkSeconds;
  best->seconds = total.seconds();
  return std::move(*best);
}

/// One lazy loop at options.targetHexes, starting with the rows in `lazy` (constraints an
/// earlier run added); on return `lazy` also holds the rows this run added.
QuantizationResult quantizeOnce(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                                const QuantizeOptions& options, std::vector<Constraint>& lazy,
                                ClusterGroups* clusterGroups) {
  core::Stopwatch total;
  checkQuantizeOptions(options);  // before any allocation (quantize_limits.hpp)
  QuantizationResult r;
  r.target = options.targetHexes;
  r.solver = std::string(toString(options.solver));
  const ArcLengths ell = targetLengths(tm, options.targetHexes, &r.scale);
  const CriticalEntities entities = findCriticalEntities(tm, options.mode);
  const ObjectAngles angles = computeObjectAngles(map, tm, options.refinableLayout);

  solve::IntegerProgram program;
  program.numVars = tm.arcs.size();
  program.varTarget = values(ell);
  // Both objectives are built: the chosen one drives the solver, both are reported.
  const FeatureObjective featureObjective = buildFeatureObjective(tm, ell, options.targetHexes);
  if (options.objective == ObjectiveKind::kFeature) {
    program.objective = featureForms(featureObjective, ell);
  } else {
    for (ArcId a : ell.ids()) {
      const double target = options.targetJitter != 0
                                ? ell[a] * targetJitterFactor(options.targetJitter, a.index())
                                : ell[a];
      program.objective.push_back({{{a.index(), 1}}, target, 1.0});
    }
  }

  std::vector<Constraint> constraints = consistencyConstraints(tm);
  for (Constraint& c : curveLengthConstraints(entities)) constraints.push_back(std::move(c));
  for (Constraint& c : selfAdjacencyConstraints(tm)) constraints.push_back(std::move(c));
  if (options.geometryRules)
    for (Constraint& c : curvedCurveConstraints(map.mesh, tm, entities))
      constraints.push_back(std::move(c));
  for (const Constraint& c : options.extraRows) {
    for (const ArcTerm& t : c.terms)
      if (t.arc.index() >= tm.arcs.size())
        throw Error(ErrorCode::kInvalidArgument, "an extra quantization row names arc " +
                                                     std::to_string(t.arc.index()) +
                                                     ", which the T-mesh does not have");
    constraints.push_back(c);
  }
  std::set<std::vector<std::uint32_t>> lazySupports;  // supports (and rhs) of lazy rows
  auto supportKey = [](const std::vector<ArcId>& arcs, long rhs) {
    std::vector<std::uint32_t> key;
    for (ArcId a : arcs) key.push_back(a.index());
    key.push_back(static_cast<std::uint32_t>(-rhs));  // rows differ by their rhs too
    return key;
  };
  for (const Constraint& c : lazy) {
    std::vector<ArcId> arcs;
    for (const ArcTerm& t : c.terms) arcs.push_back(t.arc);
    if (lazySupports.insert(supportKey(arcs, c.rhs)).second) constraints.push_back(c);
  }

  std::unique_ptr<solve::Solver> solver = makeSolver(options);
  Quantization q(tm.arcs.size(), 0);
  for (int iteration = 1;; ++iteration) {
    if (iteration > options.maxIterations) {
      throw Error(ErrorCode::kInvalidStructure, "lazy quantization did not converge in " +
                                                    std::to_string(options.maxIterations) +
                                                    " iterations");
    }
    r.lazyIterations = iteration;
    program.rows.clear();
    for (const Constraint& c : constraints) program.rows.push_back(toRow(c));

    core::Stopwatch watch;
    solve::SolveOptions so;
    so.timeLimitSeconds = std::max(1.0, options.timeLimitSeconds - r.solveSeconds);
    so.warmStart = values(q);
    const solve::SolveResult sr = solver->solve(program, so);
    r.solveSeconds += watch.seconds();
    if (sr.status == solve::SolveStatus::kInfeasible || sr.status == solve::SolveStatus::kFailed) {
      throw Error(ErrorCode::kInvalidStructure, "solver '" + solver->name() + "' returned " +
                                                    std::string(solve::toString(sr.status)) + ": " +
                                                    sr.message);
    }
    q = toQuantization(sr.x);
    r.objective = sr.objective;
    r.lowerBound = sr.lowerBound;
    r.solverStatus = std::string(solve::toString(sr.status));
    const std::string violation = solve::firstViolation(program, values(q));
    if (!violation.empty())
      throw Error(ErrorCode::kInternal, "solver returned an infeasible point: " + violation);

    watch.restart();
    const std::vector<StructureViolation> found =
        findViolations(map, tm, entities, angles, options, q);
    r.checkSeconds += watch.seconds();
    std::size_t added = 0;
    std::map<std::int32_t, std::size_t> groupOf;  // this iteration's clusters → their groups
    const std::size_t iterationStart = lazy.size();
    for (const StructureViolation& v : found) {
      if (v.zeroArcs.empty()) {
        throw Error(
            ErrorCode::kInternal,
            "structure violation without a zero arc on its arc path (" + v.description + ")");
      }
      if (!lazySupports.insert(supportKey(v.zeroArcs, v.rhs)).second) continue;
      constraints.push_back(constraintFor(v));
      lazy.push_back(constraints.back());
      ++added;
      if (clusterGroups != nullptr && v.cluster >= 0) {
        const auto [it, fresh] = groupOf.try_emplace(v.cluster, clusterGroups->size());
        if (fresh) clusterGroups->push_back({{}, 0, 0, v.clusterIndex, v.clusterArcs});
        (*clusterGroups)[it->second].rows.push_back(lazy.size() - 1);
      }
    }
    for (const auto& [cluster, group] : groupOf) {
      (*clusterGroups)[group].iterationStart = iterationStart;
      (*clusterGroups)[group].iterationEnd = lazy.size();
    }
    core::reportIteration(options.progress, "quantize",
                          "lazy iteration " + std::to_string(iteration) + ": objective " +
                              core::formatNumber(r.objective) + ", " +
                              std::to_string(found.size()) + " violation(s), " +
                              std::to_string(added) + " row(s) added, " +
                              std::to_string(constraints.size()) + " in all",
                          total.seconds());
    if (added == 0) {
      if (!found.empty()) {
        throw Error(ErrorCode::kInternal,
                    "structure violations persist although their constraints hold (" +
                        found.front().description + ")");
      }
      break;
    }
  }

  r.q = q;
  r.hexes = hexCount(tm, q);
  r.featureDistortion = featureDistortion(featureObjective, ell, q);
  r.arcDistortion = arcDistortion(ell, q);
  r.featureObjective = r.featureDistortion + featureObjective.lambda * r.arcDistortion;
  // A jittered objective's value means nothing outside its run; report d_arc at the true ℓ.
  if (options.targetJitter != 0 && options.objective == ObjectiveKind::kArc)
    r.objective = r.arcDistortion;
  r.featurePaths = featureObjective.paths.size();
  r.thicknessPaths = featureObjective.thickness.size();
  r.constraints = constraints.size();
  for (const Constraint& c : constraints) ++r.constraintsByKind[c.kind];
  for (long v : q) r.zeroArcs += v == 0;
  r.seconds = total.seconds();
  return r;
}

}  // namespace

QuantizationResult quantize(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                            const QuantizeOptions& options) {
  if (options.coarsest) return quantizeCoarsest(map, tm, options);
  return quantizeRelaxed(map, tm, options);
}

}  // namespace flexhex::quant
