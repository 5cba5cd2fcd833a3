// Block-structured meshes: layout, per-sheet fine quantization, fine mesh
// (pipeline/block_structured.hpp).
#include "flexhex/pipeline/block_structured.hpp"

#include <cstdint>
#include <optional>
#include <set>
#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/core/format.hpp"
#include "flexhex/core/progress.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/hex/hex_connectivity.hpp"
#include "flexhex/pipeline/meshability_cut.hpp"

namespace flexhex::pipeline {

namespace {

/// One attempt: the layout at options.layout's target, its refinement and the fine mesh.
BlockStructuredResult attemptOnce(const Prepared& input, const BlockStructuredOptions& options) {
  BlockStructuredResult r;
  // Stages: the layout's (makeHexMesh: quantize … certify), then "refine" and the fine mesh's
  // "verify", "place", "improve", "certify", all on options.layout.progress.
  const core::ProgressSink& progress = options.layout.progress;
  core::Stopwatch watch;
  HexMeshOptions layoutOptions = options.layout;
  layoutOptions.meshabilityRetries = 0;  // the job's own rungs below retry a refused fine mesh
  if (progress) {
    // The layout's stages and iterations, named as the layout's.
    layoutOptions.progress = [&progress](const core::ProgressEvent& e) {
      const std::string stage = "layout " + std::string(e.stage);
      core::ProgressEvent named = e;
      named.stage = stage;
      progress(named);
    };
  }
  r.layout = makeHexMesh(input, layoutOptions);
  r.seconds.layout = watch.seconds();

  watch = core::Stopwatch();
  std::optional<core::ProgressStage> stage;
  stage.emplace(progress, "refine");
  const quant::Quantization& q = r.layout.quantization.q;
  const hex::HexConnectivity coarse = hex::buildHexConnectivity(input.tm, q);
  r.sheets = hex::findSheets(input.map, input.tm, q, coarse, r.layout.mesh.mesh.positions);
  r.counts = hex::chooseSheetCounts(r.sheets, options.targetHexes);
  r.refined = hex::refineQuantization(input.tm, q, coarse, r.sheets, r.counts.n);
  r.seconds.refine = watch.seconds();
  stage.emplace(progress, "verify");

  // The refinement of a verified layout is valid by construction; check it all the same,
  // with the same verifier, before building a mesh from it.
  watch = core::Stopwatch();
  r.fineVerification = hex::verifyQuantization(input.map, input.tm, r.refined.q,
                                               verifyOptionsFor(options.layout.quantize));
  r.seconds.verify = watch.seconds();
  if (!r.fineVerification.ok()) {
    throw core::Error(core::ErrorCode::kInvalidStructure,
                      "the fine quantization of the layout failed independent verification (" +
                          r.fineVerification.problems.front() + "); no mesh built");
  }

  stage.emplace(progress, "place");
  watch = core::Stopwatch();
  const hex::HexConnectivity fine = hex::buildHexConnectivity(input.tm, r.refined.q);
  r.block = hex::coarseHexOf(input.tm, q, coarse, r.refined, fine);
  r.mesh = hex::placeHexMesh(input.map, input.tm, r.refined.q, fine, &r.refined.refinement);
  r.placedQuality = hex::measureQuality(r.mesh.mesh);
  r.seconds.place = watch.seconds();
  const bool required = options.layout.minQuality > 0;
  r.certificateRequired = required;
  const std::vector<core::Vec3d> placed = r.mesh.mesh.positions;
  auto improveAndCertify = [&](const hex::ImproveOptions& io) {
    if (options.layout.improve) {
      stage.emplace(progress, "improve");
      r.improve = hex::improveHexMesh(r.mesh, input.map, input.tm, io);
      r.seconds.improve += r.improve.seconds;
      r.quality = hex::measureQuality(r.mesh.mesh);
    } else {
      r.quality = r.placedQuality;
    }
    r.belowMinQuality = r.quality.below(options.layout.minQuality);
    stage.emplace(progress, "certify");
    r.certificate = hex::certifyMeshJacobians(r.mesh.mesh, options.layout.certificate);
    r.seconds.certify += r.certificate.seconds;
  };
  improveAndCertify(options.layout.improveOptions);
  // The certificate decides validity, and the 9 points of the scaled Jacobian miss fine hexes
  // inverted inside (n08c, s06c, s17c, 2012_ellipsoid-c, 2017_femur-shell1 at 10⁴): then run
  // it again from the placement with the energy at 27 points per hex (about 3× slower, so only
  // then); the second result is kept if it is valid or has fewer refused hexes.
  // Only where every hex passes at its 9 points (the inverted-inside case): hexes refused at
  // their corners are left to the fallback ladder (the 27-point run can take minutes: 353 s
  // on n08c_pentapyr on the loaded 2-core machine).
  if (options.layout.improve && required && r.belowMinQuality == 0 &&
      !r.certificate.allCertified() && !options.layout.improveOptions.interiorPoints) {
    auto refused = [](const BlockStructuredResult& x) {
      return x.belowMinQuality + (x.certificate.verdict.size() - x.certificate.certified);
    };
    const std::size_t before = refused(r);
    const std::vector<core::Vec3d> first = r.mesh.mesh.positions;
    const hex::ImproveReport firstImprove = r.improve;
    const hex::HexQuality firstQuality = r.quality;
    const hex::MeshJacobianCertificate firstCertificate = r.certificate;
    const std::size_t firstBelow = r.belowMinQuality;
    r.mesh.mesh.positions = placed;
    hex::ImproveOptions lattice = options.layout.improveOptions;
    lattice.interiorPoints = true;
    improveAndCertify(lattice);
    r.interiorPointsTried = true;
    if (r.valid() || refused(r) < before) {
      r.interiorPointsKept = true;
    } else {
      r.mesh.mesh.positions = first;
      r.improve = firstImprove;
      r.quality = firstQuality;
      r.certificate = firstCertificate;
      r.belowMinQuality = firstBelow;
    }
  }
  // Hexes that pass at the energy's points but that the certificate still refuses (on
  // 2017_femur-shell1 det J < 0 at quarter points such as (0, 1, ¼), between the 27): untangle
  // them and the hexes sharing a vertex with them again with the energy on the 5×5×5 lattice
  // there (hex::untangleDensely), from the result so far; kept only if fewer hexes are refused.
  if (options.layout.improve && required && r.belowMinQuality == 0 &&
      !r.certificate.allCertified()) {
    std::vector<std::uint8_t> touched(r.mesh.mesh.positions.size(), 0);
    for (std::size_t h = 0; h < r.certificate.verdict.size(); ++h)
      if (r.certificate.verdict[h] != hex::JacobianVerdict::kPositive)
        for (auto v : r.mesh.mesh.hexes[h]) touched[v] = 1;
    std::vector<std::uint32_t> dense;
    for (std::uint32_t h = 0; h < r.mesh.mesh.hexes.size(); ++h) {
      bool t = false;
      for (auto v : r.mesh.mesh.hexes[h]) t = t || touched[v];
      if (t) dense.push_back(h);
    }
    stage.emplace(progress, "improve");
    const std::vector<core::Vec3d> kept = r.mesh.mesh.positions;
    hex::ImproveOptions io = options.layout.improveOptions;
    io.interiorPoints = io.interiorPoints || r.interiorPointsKept;
    const hex::ImproveReport dr = hex::untangleDensely(r.mesh, input.map, input.tm, io, dense);
    r.seconds.improve += dr.seconds;
    const hex::HexQuality quality = hex::measureQuality(r.mesh.mesh);
    stage.emplace(progress, "certify");
    const hex::MeshJacobianCertificate certificate =
        hex::certifyMeshJacobians(r.mesh.mesh, options.layout.certificate);
    r.seconds.certify += certificate.seconds;
    const std::size_t below = quality.below(options.layout.minQuality);
    r.denseTried = true;
    r.denseHexes = dense.size();
    if (below + (certificate.verdict.size() - certificate.certified) <
        r.certificate.verdict.size() - r.certificate.certified) {
      r.denseKept = true;
      r.quality = quality;
      r.certificate = certificate;
      r.belowMinQuality = below;
      r.improve.iterations += dr.iterations;
      r.improve.epsilonUpdates += dr.epsilonUpdates;
      r.improve.hitCap = r.improve.hitCap || dr.hitCap;
      r.improve.minScaledJacobianAfter = dr.minScaledJacobianAfter;
      r.improve.meanScaledJacobianAfter = dr.meanScaledJacobianAfter;
      r.improve.invertedAfter = dr.invertedAfter;
      r.improve.scaledJacobians = dr.scaledJacobians;
      r.improve.seconds += dr.seconds;
      for (const auto& line : dr.phases) r.improve.phases.push_back(line);
      for (const auto& line : dr.notes) r.improve.notes.push_back(line);
    } else {
      r.mesh.mesh.positions = kept;
    }
  }
  stage.reset();
  return r;
}

std::string refusalOf(const BlockStructuredResult& r, double minQuality) {
  if (r.valid() && r.layoutValid()) return "";
  using core::formatNumber;
  std::string s;
  if (!r.layoutValid())
    s = std::to_string(r.layout.belowMinQuality) + " layout hex(es) below scaled Jacobian " +
        formatNumber(minQuality) + "; ";
  if (!r.valid())
    s += std::to_string(r.belowMinQuality) + " fine hex(es) below scaled Jacobian " +
         formatNumber(minQuality) + " (min " + formatNumber(r.quality.minScaledJacobian, 3) +
         "), " + std::to_string(r.certificate.verdict.size() - r.certificate.certified) +
         " not certified";
  else
    s += "fine mesh valid";
  return s;
}

}  // namespace

std::string_view toString(AttemptKind kind) {
  switch (kind) {
    case AttemptKind::kRequested:
      return "requested";
    case AttemptKind::kCut:
      return "cut";
    case AttemptKind::kStricterMode:
      return "stricter_mode";
    case AttemptKind::kFinerTarget:
      return "finer_target";
  }
  return "?";
}

std::string describe(const LayoutAttempt& a) {
  std::string s = "layout target " +
                  (a.layoutTarget > 0 ? core::formatNumber(a.layoutTarget) : "coarsest") + ", " +
                  std::string(quant::toString(a.mode));
  if (a.cutRows > 0) s += ", " + std::to_string(a.cutRows) + " cut row(s)";
  return s;
}

BlockStructuredResult makeBlockStructuredMesh(const Prepared& input,
                                              const BlockStructuredOptions& options) {
  if (options.layoutRetries < 0 || options.layoutCuts < 0 || !(options.layoutRetryFactor > 1))
    throw core::Error(core::ErrorCode::kInvalidArgument,
                      "block-structured fallback: layout cuts and retries must be ≥ 0 and the "
                      "factor > 1");
  core::Stopwatch total;
  const quant::SingularityMode requested = options.layout.quantize.mode;
  // The stricter modes, strictest last: each one's solutions are feasible for the ones before.
  std::vector<quant::SingularityMode> stricter;
  if (options.stricterModes && requested == quant::SingularityMode::kFlexible)
    stricter = {quant::SingularityMode::kPadded, quant::SingularityMode::kFixed};
  else if (options.stricterModes && requested == quant::SingularityMode::kPadded)
    stricter = {quant::SingularityMode::kFixed};
  BlockStructuredOptions attempt = options;
  attempt.layout.quantize.refinableLayout = options.refinableLayout;
  std::vector<LayoutAttempt> attempts;
  AttemptKind kind = AttemptKind::kRequested;
  int cuts = 0, retries = 0;
  // The cut rows so far (each cut rung keeps the ones before) and those of the last refused
  // layout in the mode asked for, not yet tried.
  std::vector<quant::Constraint> cutRows, pendingCuts;
  std::size_t nextStricter = 0;
  std::optional<BlockStructuredResult> r;
  for (;;) {
    quant::QuantizeOptions& qo = attempt.layout.quantize;
    LayoutAttempt a;
    a.kind = kind;
    a.mode = qo.mode;
    a.cutRows = qo.extraRows.size();
    a.layoutTarget = qo.coarsest ? 0 : qo.targetHexes;
    if (!attempts.empty())
      core::reportIteration(options.layout.progress, "fallback",
                            "attempt " + std::to_string(attempts.size()) + " refused (" +
                                attempts.back().refusal + "): " + describe(a),
                            total.seconds());
    r.reset();
    std::optional<core::Error> error;
    try {
      r = attemptOnce(input, attempt);
      a.layoutBlocks = r->layoutBlocks();
      a.layoutValid = r->layoutValid();
      a.valid = r->valid();
      a.refusal = refusalOf(*r, options.layout.minQuality);
    } catch (const core::Error& e) {
      // A layout (or its refinement) that fails verification, or cut rows the lazy loop cannot
      // satisfy: the next rung may not.
      if (e.code() != core::ErrorCode::kInvalidStructure) throw;
      error = e;
      a.refusal = e.what();
    }
    attempts.push_back(a);
    // The fine mesh is what the job is for; an invalid layout alone is no reason to retry
    // when its refinement is valid, but `--layout-output` will not write it.
    if (r && r->valid()) break;

    // The next rung at the same target (docs/design.md "Block-structured meshes"): the
    // stricter modes but the strictest (padded, for flexible), then the cuts in the mode asked
    // for, then the strictest mode (fixed); then the ladder. On the 5 samples refused at
    // flexible layout 1 this order gave the coarsest valid layouts: padded is one attempt and
    // coarser than the cuts where it meshes (s05c 18 against 22 blocks, s11c 22 against 26);
    // fixed is usually the finest (n09c 48 blocks against the cut's 15).
    bool next = false;
    if (r && qo.mode == requested && kind != AttemptKind::kFinerTarget) {
      // The cut answers the last refused layout in the mode asked for; the refused q violates
      // each new row and satisfied the ones before, so the rows are new.
      pendingCuts = meshabilityCuts(input.tm, r->layout.quantization.q,
                                    refusedBlocks(*r, options.layout.minQuality));
    }
    if (kind != AttemptKind::kFinerTarget) {
      if (nextStricter + 1 < stricter.size()) {
        qo.mode = stricter[nextStricter++];
        qo.extraRows.clear();
        kind = AttemptKind::kStricterMode;
        next = true;
      } else if (cuts < options.layoutCuts && !pendingCuts.empty()) {
        for (quant::Constraint& c : pendingCuts) cutRows.push_back(std::move(c));
        pendingCuts.clear();
        qo.mode = requested;
        qo.extraRows = cutRows;
        kind = AttemptKind::kCut;
        ++cuts;
        next = true;
      } else if (nextStricter < stricter.size()) {
        qo.mode = stricter[nextStricter++];
        qo.extraRows.clear();
        kind = AttemptKind::kStricterMode;
        next = true;
      }
    }
    if (!next && retries < options.layoutRetries) {
      // The next, finer layout in the mode asked for: a numeric target (coarsest mode has none
      // to multiply).
      ++retries;
      qo.mode = requested;
      qo.extraRows.clear();
      qo.targetHexes =
          qo.coarsest ? options.layoutRetryFactor : qo.targetHexes * options.layoutRetryFactor;
      qo.coarsest = false;
      kind = AttemptKind::kFinerTarget;
      next = true;
    }
    if (!next) {
      if (!r) throw *error;
      break;  // the last attempt, refused: returned with valid() false
    }
  }
  r->attempts = std::move(attempts);
  r->totalSeconds = total.seconds();
  return std::move(*r);
}

std::vector<hex::HexId> refusedBlocks(const BlockStructuredResult& r, double minQuality) {
  std::set<std::uint32_t> blocks;
  for (hex::HexId h : refusedHexes(r.quality, r.certificate, r.certificateRequired, minQuality))
    if (h.index() < r.block.size()) blocks.insert(r.block[h].index());
  const HexMeshResult& layout = r.layout;
  for (hex::HexId h :
       refusedHexes(layout.quality, layout.certificate, layout.certificateRequired, minQuality))
    blocks.insert(h.index());
  std::vector<hex::HexId> out;
  out.reserve(blocks.size());
  for (std::uint32_t b : blocks) out.push_back(hex::HexId::fromIndex(b));
  return out;
}

std::vector<io::HexCellField> fineCellData(const BlockStructuredResult& r) {
  std::vector<double> block;
  block.reserve(r.block.size());
  for (hex::HexId b : r.block) block.push_back(static_cast<double>(b.index()));
  return {{"scaled_jacobian", r.quality.scaledJacobian}, {"block", std::move(block)}};
}

std::vector<io::HexCellField> layoutCellData(const BlockStructuredResult& r) {
  std::vector<double> ids(r.layoutBlocks());
  for (std::size_t h = 0; h < ids.size(); ++h) ids[h] = static_cast<double>(h);
  return {{"scaled_jacobian", r.layout.quality.scaledJacobian}, {"block", std::move(ids)}};
}

}  // namespace flexhex::pipeline
