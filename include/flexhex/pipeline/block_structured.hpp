#pragma once
/// Block-structured hex meshes (issue #11 item 3, paper §6 "Block structuring"): quantize at a
/// coarse layout target, take the coarse hex mesh (zero elements collapsed) as the block
/// layout, quantize that layout a second time, strictly positive, at the fine target — one
/// integer per sheet of the layout (hex/sheets.hpp) — and mesh the result. Every fine hex lies
/// in exactly one layout block, and every block is a structured n_u × n_v × n_w grid.
///
/// Geometry: the fine mesh is the T-mesh quantization that refines the coarse one
/// (hex/grid_refinement.hpp), placed through the seamless map at the fine vertices' fractional
/// coarse positions, with features constrained as in placement.hpp, then improved by
/// hex::improveHexMesh. The layout itself is placed and improved the same way (at its own
/// resolution), for `--layout-out`.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "flexhex/hex/grid_refinement.hpp"
#include "flexhex/hex/sheets.hpp"
#include "flexhex/io/hex_mesh_writer.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"

namespace flexhex::pipeline {

struct BlockStructuredOptions {
  /// The layout's quantization (targetHexes = LAYOUT_TARGET, or coarsest), the improvement of
  /// both meshes and the validity threshold.
  HexMeshOptions layout;
  /// Fine target N: the per-sheet scale is chosen so that Σ_hex n_u n_v n_w is nearest to it.
  double targetHexes = 1000;
  /// Same-target rungs (docs/design.md "Block-structured meshes"), tried in this order when the
  /// fine mesh or the layout is refused, before any finer layout target: with stricterModes,
  /// padded mode (if flexible was asked for); then up to layoutCuts re-quantizations in the
  /// mode asked for with meshability cuts added (meshability_cut.hpp; skipped when the refused
  /// blocks have no collapsed arc); then, with stricterModes, fixed mode (if flexible or
  /// padded was asked for). A stricter mode's quantization satisfies every constraint of the
  /// looser one (paper §4.3), so it is a layout at the target asked for — only not that
  /// mode's optimum. 0 / false: off.
  int layoutCuts = 3;
  bool stricterModes = true;
  /// Fallback ladder, after the same-target rungs: the job is run again at a finer layout
  /// target in the mode asked for, layoutRetryFactor times the last one (in coarsest mode:
  /// starting at layoutRetryFactor), at most layoutRetries times; the first valid attempt is
  /// kept, else the last. Every attempt is in BlockStructuredResult::attempts. 0: no ladder.
  int layoutRetries = 2;
  double layoutRetryFactor = 10;
  /// Quantize the layout with the refinable-layout rules (QuantizeOptions::refinableLayout,
  /// overriding layout.quantize's): the layout is refined, so hex edges and corners on curved
  /// boundary must be meshable at the fine resolution, not only as chords. false: the plain
  /// rules (`--layout-rules chord`).
  bool refinableLayout = true;
};

/// Why an attempt ran (BlockStructuredOptions: the rungs in order).
enum class AttemptKind : std::uint8_t {
  kRequested,     ///< the layout asked for
  kCut,           ///< same target and mode, with meshability cuts (layoutCuts)
  kStricterMode,  ///< same target, a stricter singularity mode (stricterModes)
  kFinerTarget,   ///< the fallback ladder: a finer layout target (layoutRetries)
};
/// "requested", "cut", "stricter_mode", "finer_target" (JSON `layout_attempts[].kind`).
std::string_view toString(AttemptKind kind);

/// One run of the layout and fine mesh (BlockStructuredResult::attempts).
struct LayoutAttempt {
  AttemptKind kind = AttemptKind::kRequested;
  quant::SingularityMode mode = quant::SingularityMode::kFlexible;  ///< the layout's mode
  std::size_t cutRows = 0;  ///< meshability cut rows the layout was quantized with
  double layoutTarget = 0;  ///< the layout's target hex count (0: coarsest)
  std::size_t layoutBlocks = 0;
  bool layoutValid = false, valid = false;
  /// Why the attempt was refused ("" if it was valid): the verifier's problem, or how many
  /// fine hexes are below minQuality / not certified.
  std::string refusal;
};
/// "layout target 1, flexible", "…, flexible, 3 cut row(s)" (text output and progress).
std::string describe(const LayoutAttempt& attempt);

struct BlockStructuredResult {
  /// The layout: its verified quantization and its own placed (and improved) hex mesh, whose
  /// hex i is layout block i.
  HexMeshResult layout;
  hex::SheetDecomposition sheets;
  hex::SheetCounts counts;
  hex::RefinedQuantization refined;              ///< the fine quantization of the T-mesh
  hex::HexVerification fineVerification;         ///< of refined.q, independently
  hex::PlacedHexMesh mesh;                       ///< the fine mesh
  core::IdVector<hex::HexId, hex::HexId> block;  ///< each fine hex's layout block (layout hex)
  hex::HexQuality placedQuality, quality;        ///< of the fine mesh
  hex::ImproveReport improve;                    ///< of the fine mesh (of the kept run)
  /// The first improvement left hexes uncertified, so it was run again from the placement
  /// with ImproveOptions::interiorPoints (tried), and that result was kept (kept).
  bool interiorPointsTried = false, interiorPointsKept = false;
  /// Hexes were still refused by the certificate alone, so those and the hexes sharing a vertex
  /// with them (denseHexes) were untangled again on the 5×5×5 lattice (hex::untangleDensely;
  /// tried), and that result was kept (kept: fewer refused hexes).
  bool denseTried = false, denseKept = false;
  std::size_t denseHexes = 0;
  std::size_t belowMinQuality = 0;  ///< fine hexes below minQuality
  /// det J > 0 on the whole of every fine hex (as for HexMeshResult), required when
  /// minQuality > 0.
  hex::MeshJacobianCertificate certificate;
  bool certificateRequired = true;
  struct Seconds {
    double layout = 0, refine = 0, verify = 0, place = 0, improve = 0, certify = 0;
  } seconds;  ///< of the attempt kept
  /// Every attempt of the fallback ladder in order, the kept one last (one entry without a
  /// fallback); totalSeconds covers all of them.
  std::vector<LayoutAttempt> attempts;
  double totalSeconds = 0;
  /// Not the first attempt kept (a same-target rung or the ladder).
  [[nodiscard]] bool fellBack() const { return attempts.size() > 1; }
  /// The kept attempt's layout target is the one asked for (first attempt or a same-target rung).
  [[nodiscard]] bool atRequestedTarget() const {
    return !attempts.empty() && attempts.back().layoutTarget == attempts.front().layoutTarget;
  }
  [[nodiscard]] bool valid() const {
    return belowMinQuality == 0 && (!certificateRequired || certificate.allCertified());
  }
  [[nodiscard]] bool layoutValid() const { return layout.valid(); }
  [[nodiscard]] std::size_t layoutBlocks() const { return layout.mesh.mesh.numHexes(); }
};

/// Runs the layout job (makeHexMesh with options.layout; its errors, e.g. kInvalidStructure for
/// a layout that fails verification), then the fine quantization of the layout, its
/// independent verification (kInvalidStructure if it fails — it should not, by construction),
/// placement and improvement; then, while the attempt is refused, the same-target rungs and
/// the fallback ladder (BlockStructuredOptions). kInvalidStructure of a last attempt
/// propagates; an invalid fine mesh is returned with valid() false.
BlockStructuredResult makeBlockStructuredMesh(const Prepared& input,
                                              const BlockStructuredOptions& options);

/// The cell data `hexmesh --block-structured` writes (CLI and Python alike): for the fine mesh
/// `scaled_jacobian` and `block` (its layout hex), for the layout `scaled_jacobian` and `block`
/// (its own hex index, so that both files colour alike).
/// The layout blocks (layout hex ids) of a refused attempt: those holding a fine hex below
/// minQuality or not certified positive (if the certificate is required), and the layout's
/// own hexes that are refused the same way. Ascending, without repeats.
[[nodiscard]] std::vector<hex::HexId> refusedBlocks(const BlockStructuredResult& r,
                                                    double minQuality);

[[nodiscard]] std::vector<io::HexCellField> fineCellData(const BlockStructuredResult& result);
[[nodiscard]] std::vector<io::HexCellField> layoutCellData(const BlockStructuredResult& result);

}  // namespace flexhex::pipeline
