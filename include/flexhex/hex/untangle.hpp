#pragma once
/// Untangling and smoothing of a placed hex mesh (DESIGN §3.5 step 4), with features kept:
/// feature nodes stay fixed, feature-curve vertices slide along their curve, surface vertices
/// on their feature (or boundary) surface, interior vertices move freely.
///
/// Energy (after Garanzha et al., "Foldover-free maps in 50 lines of code", 2021): for every
/// corner (and the centre) of every hex, with J the corner's edge matrix divided by the hex's
/// reference size s (the cube root of its block's object volume per hex),
///     f(J) = ½ · |J|²_F / (3 χ(det J, ε)^{2/3}) + ½ · (det² J + 1) / (2 χ(det J, ε)),
///     χ(D, ε) = (D + √(D² + 4ε²)) / 2,
/// a shape term (1 for a cube corner) and a volume term (1 at the reference volume). χ keeps f
/// finite for inverted corners, so an inverted start can be optimised; ε shrinks as the mesh
/// untangles, and f grows without bound as a corner approaches inversion once ε is small.
///
/// Two minimisers of that energy (ImproveOptions::method):
///  - kGlobal (default, hex/global_untangle.hpp): L-BFGS over all movable vertices at once,
///    with Garanzha et al.'s ε continuation until no hex is inverted (where it stops with hexes
///    still inverted, a local escape: their neighbourhood re-initialised by Laplacian smoothing
///    and the continuation run again there), then a quality phase at
///    small ε whose line search never lets a hex invert, then a max-min phase that reweights
///    the worst hexes (raises the minimum scaled Jacobian, not only the energy).
///  - kLocal: the older Gauss–Seidel pass over the vertices of poor hexes and their
///    neighbours: a gradient step per vertex with backtracking, projected onto its feature.
///
/// No guarantee: a mesh whose bad hexes have only fixed corners (e.g. a one-hex triangular
/// prism, whose layout forces a flat corner) cannot be repaired; the report counts them.
/// Every cap that stops a phase before it converged is recorded in the report (hitCap, notes).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "flexhex/hex/placement.hpp"
#include "flexhex/mesh/seamless_map.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::hex {

enum class UntangleMethod { kGlobal, kLocal };

struct ImproveOptions {
  UntangleMethod method = UntangleMethod::kGlobal;
  /// kLocal: Gauss–Seidel sweeps at most.
  int maxSweeps = 200;
  /// kLocal: hexes whose scaled Jacobian is below this are worked on, with their neighbourhood.
  double goodScaledJacobian = 0.3;
  /// kGlobal: the vertices optimised are those of the hexes below this scaled Jacobian, and
  /// `regionRings` layers of hexes around them (the rest of the mesh is already good and
  /// optimising it all would make large meshes slow).
  double qualityThreshold = 0.5;
  int regionRings = 3;
  /// kGlobal: meshes of at most this many hexes are optimised whole in the quality phase.
  std::size_t wholeMeshHexes = 20000;
  /// kGlobal, larger meshes: a spring regionAnchor · |x − x₀|² / s² on every movable vertex
  /// (x₀ its start, s its smallest hex's reference size), so that a region cannot drift away
  /// from its pinned surroundings: in every max-min run, and in a second quality run (from the
  /// same start) when the first one ends no better than it started. 0: no spring.
  double regionAnchor = 3;
  /// kGlobal: L-BFGS iterations at most over all phases (untangling, quality, max-min).
  int maxIterations = 5000;
  /// kGlobal: ε updates at most in the untangling phase, L-BFGS iterations per update.
  int maxEpsilonUpdates = 100;
  int untangleIterations = 50;
  /// kGlobal, only where the ε continuation ends with hexes still inverted (global_untangle.hpp,
  /// phase 1b): rounds at most of the local escape — the inverted hexes and escapeRings rings
  /// (+ escapeRingStep per round) re-initialised by escapeSmoothing Laplacian sweeps, then the
  /// continuation on that region; a round is kept only if fewer hexes are left inverted. The
  /// escape adds escapeIterations L-BFGS iterations to the budget. 0 rounds: no escape.
  int escapeRounds = 4;
  int escapeRings = 2;
  int escapeRingStep = 1;
  int escapeSmoothing = 50;
  int escapeIterations = 3000;
  /// kGlobal: L-BFGS iterations at most per quality / max-min run.
  int qualityIterations = 1000;
  /// kGlobal: reweighting rounds at most of the max-min phase (it stops at the first round
  /// that does not raise the minimum scaled Jacobian by 1e-3).
  int maxMinRounds = 4;
  /// kGlobal: afterwards, run the kLocal pass too if no hex is inverted but one is still below
  /// goodScaledJacobian.
  bool polishLocally = true;
  /// Both methods: the energy, the untangling's stopping test and the no-inversion guard also
  /// at the 18 edge midpoints and face centres of every hex (hex_energy.hpp), not only at its
  /// 8 corners and centre: a hex can be inverted inside with those 9 positive, and the
  /// Jacobian certificate refuses it. About 3× the energy's cost; the block-structured fine
  /// mesh turns it on (its hexes at layout corners on smooth geometry are nearly flat).
  bool interiorPoints = false;
  /// kGlobal: run the quality phases after untangling (off: stop as soon as nothing is
  /// inverted).
  bool optimizeQuality = true;
};

struct ImproveReport {
  double minScaledJacobianBefore = 0, minScaledJacobianAfter = 0;
  double meanScaledJacobianBefore = 0, meanScaledJacobianAfter = 0;
  std::size_t invertedBefore = 0, invertedAfter = 0;  ///< hexes with scaled Jacobian ≤ 0
  /// Inverted or degenerate hexes at the end all of whose corners are fixed feature nodes: no
  /// vertex motion can repair them (the layout forces them).
  std::size_t unrepairable = 0;
  UntangleMethod method = UntangleMethod::kGlobal;
  int sweeps = 0;          ///< kLocal: Gauss–Seidel sweeps
  int iterations = 0;      ///< kGlobal: L-BFGS iterations, all phases
  int epsilonUpdates = 0;  ///< kGlobal: ε continuation steps
  int anchoredRuns = 0;    ///< kGlobal: runs with the spring (regionAnchor)
  int escapeRounds = 0;    ///< kGlobal: local escape rounds run (phase 1b)
  int escapesKept = 0;     ///< kGlobal: of those, kept (fewer hexes inverted after them)
  /// A sweep or iteration cap stopped a phase before it converged; `notes` says which.
  bool hitCap = false;
  std::vector<std::string> notes;
  /// kGlobal: one line per phase run (iterations, how it stopped, quality after it).
  std::vector<std::string> phases;
  std::size_t movableVertices = 0;
  double seconds = 0;
  /// Every hex's scaled Jacobian at the end (the values measureQuality gives).
  std::vector<double> scaledJacobians;
};

/// "global" / "local".
[[nodiscard]] const char* untangleMethodName(UntangleMethod m);

ImproveReport improveHexMesh(PlacedHexMesh& placed, const mesh::SeamlessMap& map,
                             const tmesh::TMesh& tm, const ImproveOptions& options = {});
/// The same, given every hex's scaled Jacobian of `placed` now (measureQuality's values; saves
/// a pass over the mesh, 0.2 s at 10⁶ hexes).
ImproveReport improveHexMesh(PlacedHexMesh& placed, const mesh::SeamlessMap& map,
                             const tmesh::TMesh& tm, const ImproveOptions& options,
                             std::vector<double> startQualities);

/// For hexes that pass at the energy's points but that the Jacobian certificate refuses
/// (detail/global_untangle.hpp pushHexes): untangles them again with their energy sampled on the
/// 5×5×5 lattice, on them and regionRings rings around. The report has the iterations, phases,
/// notes and every hex's scaled Jacobian after it; the caller certifies and keeps or undoes it.
ImproveReport untangleDensely(PlacedHexMesh& placed, const mesh::SeamlessMap& map,
                              const tmesh::TMesh& tm, const ImproveOptions& options,
                              const std::vector<std::uint32_t>& hexes);

}  // namespace flexhex::hex
