#pragma once
/// Lazy quantization (paper Algorithm 1, DESIGN §3.4): solve the integer program with the
/// current constraints, look for structure violations in the integer-grid graph of the
/// solution, add constraints for them, repeat until none is found.

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "flexhex/core/progress.hpp"
#include "flexhex/quant/constraint.hpp"
#include "flexhex/quant/critical_entities.hpp"
#include "flexhex/quant/quantization.hpp"
#include "flexhex/solve/auto_solver.hpp"
#include "flexhex/solve/exact_solver.hpp"
#include "flexhex/solve/isp_solver.hpp"

namespace flexhex::quant {

enum class ObjectiveKind : std::uint8_t {
  kArc,      ///< Σ (q − ℓ)², eq. (3)
  kFeature,  ///< feature distortion + λ Σ (q − ℓ)², eq. (10) (feature_objective.hpp)
};

/// The integer solver of the lazy loop (README "Solvers").
enum class SolverKind : std::uint8_t {
  kAuto,   ///< exact with a budget (autoExactSeconds), then isp from its best point
  kIsp,    ///< integer-sheet pump (Clp LPs)
  kExact,  ///< exact MILP reformulation (Cbc); small and medium inputs
  kBrute,  ///< enumeration of a small box; toy programs only
};

/// The names of modes, objectives and solvers as the CLI, the JSON reports and `bench` spell
/// them — the one list: fixed, flexible, padded; arc, feature; auto, isp, exact, brute.
std::string_view toString(SingularityMode mode);
std::string_view toString(ObjectiveKind objective);
std::string_view toString(SolverKind solver);
/// All names of each kind, in declaration order (for option checks and help).
std::vector<std::string> singularityModeNames();
std::vector<std::string> objectiveNames();
std::vector<std::string> solverNames();
/// The value a name stands for; std::nullopt for an unknown name.
std::optional<SingularityMode> parseSingularityMode(std::string_view name);
std::optional<ObjectiveKind> parseObjective(std::string_view name);
std::optional<SolverKind> parseSolver(std::string_view name);

struct QuantizeOptions {
  /// Target hex count V_ℓ: arc targets are ℓ = length · ∛(V_ℓ / parametric volume). The
  /// paper's coarsest setting is 1.
  double targetHexes = 1.0;
  /// Largest accepted target hex count (quantize_limits.hpp): a larger, non-finite or
  /// non-positive target is refused before any work with the memory it would need.
  double maxHexes = 5e7;
  SingularityMode mode = SingularityMode::kFixed;
  ObjectiveKind objective = ObjectiveKind::kArc;
  SolverKind solver = SolverKind::kAuto;
  /// The solvers' own options (kIsp, kExact, and both inside kAuto), and the share of the
  /// budget kAuto gives the exact solver before it falls back to the pump (seconds).
  solve::IspOptions isp;
  solve::ExactOptions exact;
  double autoExactSeconds = solve::AutoOptions{}.exactSeconds;
  /// Budget for all solver calls together (seconds).
  double timeLimitSeconds = 600;
  int maxIterations = 500;
  /// Singularity index bounds in quarter turns (flexible and padded modes, §4.3.2).
  int indexLow = -1, indexHigh = 2;
  /// Enforce the vertex rule (flexible_checks.hpp): no hex vertex with fewer hex corners than
  /// its solid angle needs. Off reproduces the paper's rule set alone, which admits degenerate
  /// layouts such as a one-hex tetrahedron.
  bool vertexRule = true;
  /// Enforce the geometry rules (ours, docs/design.md): the dihedral rule (dihedral_rule.hpp:
  /// no hex edge with fewer hexes around it than the object's dihedral angle there needs —
  /// three inside, two on a flat face) and the straight-feature rule (feature_corner_rule.hpp:
  /// no quad corner of 180° along a straight feature curve), and a priori enough hex edges
  /// along every curved critical curve (apriori_constraints.hpp: curvedCurveConstraints). Off
  /// admits layouts whose hexes must be flat, e.g. a singularity merged into a flat face or a
  /// straight feature edge, or one hex edge across a bar bent into a C.
  bool geometryRules = true;
  /// Refinable-layout variant of the vertex and geometry rules (object_angles.hpp
  /// computeObjectAngles, docs/design.md "Structure checks" item 8): judge curved boundary as
  /// a refinement of the layout sees it — a curved patch demands two hexes around a hex edge
  /// like a flat one, and a smooth boundary point two hex corners. For layouts that are then
  /// subdivided (the block-structured job); off for plain meshes, whose hex edges on curved
  /// boundary are chords (the one-hex sphere is a valid mesh at its own resolution).
  bool refinableLayout = false;
  /// Relaxation (issue #13, "lazy constraints that do not over-cut"): after the loop
  /// converges, drop its lazy rows one at a time (newest first, at most this many trials) and
  /// re-run the loop from the rest; a drop is kept if that run converges to a lower
  /// objective. The rows the loop collects on its way are sufficient, not necessary: an early
  /// row can cut off a better layout that a later one would have handled differently.
  /// Deterministic (a trial count, not a time budget). 0: off.
  int relaxTrials = 0;
  /// Cluster branches (ours, docs/design.md "Non-greedy index clusters"; paper §7.1): the index
  /// rule always splits an out-of-bounds cluster, although merging a further singularity into
  /// it could repair it too (cluster_branches.hpp). After the loop converges, up to this many
  /// branches (clusters the loop split, oldest first, times their extensions) re-run it from
  /// the rows before the split with the cluster kept merged and one extension row; a branch is
  /// kept if it converges to a better result (a lower objective; in coarsest mode fewer hexes
  /// first). Every check still runs in a branch. Runs before relaxation. Negative (default):
  /// kCoarsestClusterBranches in coarsest mode, where a branch can only lower the count, and
  /// off (0) for a single target, where each branch costs a whole loop at that target.
  int clusterBranches = -1;
  /// Arc candidate (issue #13 item 2): with the feature objective, also run the loop with the
  /// arc objective and return that result if it scores lower on the feature objective (or, in
  /// coarsest mode, has fewer hexes). Both loops enforce every rule, so either result is
  /// valid; the rows one loop collects are sufficient, not necessary, so the feature loop can
  /// end above the arc layout it could have taken (n02c_skijump flexible at 10⁴: d_feature
  /// 104.7 against the arc layout's 77.0). Costs one arc loop; ignored for the arc objective.
  bool arcCandidate = true;
  /// Coarsest mode (`--coarsest`): instead of one target, run the lazy loop at every target of
  /// kCoarsestTargets and return the result with the fewest hexes that `accept` (if set, e.g.
  /// the independent verifier) takes; ties go to the largest target, whose arc (or feature)
  /// preference is the paper's setting. targetHexes is ignored then.
  bool coarsest = false;
  /// Coarsest mode: restarts after the sweep of kCoarsestTargets (−1: kCoarsestRestarts in
  /// flexible mode, 0 in fixed and padded mode, where they changed no sample's count; 0: off).
  /// Restart k runs the arc objective's loop at each of kCoarsestRestartTargets with targetJitter =
  /// k (no relaxation, cluster branches or arc candidate) and replaces the result only with
  /// strictly fewer hexes that `accept` takes. The lazy rows a loop collects depend on the path its
  /// objective leads it along; different targets lead along different paths, and on s11c_cube_cyl
  /// one of them ends at 10 hexes (meshable) where every target of the sweep ends at 11 (not
  /// meshable). Every check runs as in any loop.
  int coarsestRestarts = -1;
  /// Arc objective only: multiply each target ℓ_a of the objective by a pseudo-random factor
  /// in [e^−1.5, e^1.5], deterministic in (seed, arc) (0: off). Only the objective changes —
  /// every check, and the reported distortions, use the true ℓ; the reported objective is
  /// d_arc at the true ℓ. For coarsest restarts.
  std::uint64_t targetJitter = 0;
  std::function<bool(const mesh::SeamlessMap&, const tmesh::TMesh&, const Quantization&)> accept;
  /// Rows the caller requires of every solution, added to the a priori rows of every lazy loop
  /// (cluster branches, relax trials and coarsest targets included; relaxation never drops
  /// them): the block-structured job's meshability cuts (pipeline/meshability_cut.hpp). Arcs
  /// must be arcs of the T-mesh (kInvalidArgument otherwise).
  std::vector<Constraint> extraRows;
  /// Every lazy iteration as it happens (ProgressEvent::kIteration, stage "quantize": its
  /// objective, the violations found and the rows added), and each coarsest target, cluster
  /// branch and relax trial. Empty: nothing reported.
  core::ProgressSink progress;
};

/// Targets tried in coarsest mode, largest first. 1 is the paper's lowest setting; smaller
/// targets make every ℓ ≈ 0, so the objective prefers short arcs over the paper's length
/// ratios and often finds fewer hexes (docs/results/quantize-coarsest.md); none of them is
/// best on every model, hence the sweep.
inline constexpr std::array<double, 3> kCoarsestTargets{1.0, 1e-2, 1e-4};
/// Coarsest restarts by default (QuantizeOptions::coarsestRestarts) and their targets.
inline constexpr int kCoarsestRestarts = 8;
inline constexpr std::array<double, 1> kCoarsestRestartTargets{1.0};
/// Cluster branches per coarsest target by default (QuantizeOptions::clusterBranches): on the
/// 47 samples 8 find every improvement that 32 find (docs/results/coarsest.md).
inline constexpr int kCoarsestClusterBranches = 8;
/// Upper bound of QuantizeOptions::relaxTrials and ::clusterBranches (each trial re-runs the
/// lazy loop; the CLI's range).
inline constexpr int kMaxRetrials = 10000;

struct QuantizationResult {
  Quantization q;
  double scale = 0, target = 0;
  long long hexes = 0;  ///< V_q
  double objective = 0;
  /// Quality measures of the result (paper §6.3), whatever the objective: d_feature (eq. 7)
  /// and d_arc (eq. 3), and the number of paths d_feature is measured on (Voronoi network,
  /// thickness paths).
  double featureDistortion = 0, arcDistortion = 0;
  std::size_t featurePaths = 0, thicknessPaths = 0;
  std::string solver, solverStatus;
  int lazyIterations = 0;
  std::size_t constraints = 0;
  std::map<ConstraintKind, std::size_t> constraintsByKind;
  std::size_t zeroArcs = 0;
  double seconds = 0, solveSeconds = 0, checkSeconds = 0;
  /// Exact solver only: proven lower bound of the last solve (−∞ if unknown).
  double lowerBound = 0;
  /// Coarsest mode: (target, hexes) of every run, −1 hexes if it threw or was not accepted.
  std::vector<std::pair<double, long long>> coarsestRuns;
  /// Relaxation: trials run, rows dropped, and the objective before it.
  int relaxTrials = 0, relaxDropped = 0;
  /// Cluster branches tried and kept (QuantizeOptions::clusterBranches).
  int clusterBranches = 0, clusterBranchesKept = 0;
  double objectiveBeforeRelax = 0;
  /// The feature objective (d_feature + λ d_arc) at q, whatever objective drove the solver.
  double featureObjective = 0;
  /// Arc candidate (QuantizeOptions::arcCandidate): whether it ran, and whether it was taken.
  bool arcCandidateRun = false, arcCandidateTaken = false;
  /// Coarsest restarts (QuantizeOptions::coarsestRestarts): loops run, and the seed of the one
  /// whose result was returned (0: none; the sweep's result was kept).
  int coarsestRestarts = 0;
  std::uint64_t coarsestRestartTaken = 0;
};

/// Runs the lazy loop (or, with options.coarsest, one per kCoarsestTargets). Throws
/// core::Error(kInvalidStructure) if the solver fails or the loop does not converge within
/// maxIterations; the result is always consistent, non-negative and free of detected violations.
QuantizationResult quantize(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                            const QuantizeOptions& options);

/// Target lengths ℓ (scaled) for a target hex count.
ArcLengths targetLengths(const tmesh::TMesh& tm, double targetHexes, double* scaleOut = nullptr);

}  // namespace flexhex::quant
