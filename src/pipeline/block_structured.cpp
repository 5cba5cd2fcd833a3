// Block-structured meshes: layout, per-sheet fine quantization, fine mesh
// (pipeline/block_structured.hpp).
#include "flexhex/pipeline/block_structured.hpp"

#include <optional>
#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/core/progress.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/hex/hex_connectivity.hpp"

namespace flexhex::pipeline {

BlockStructuredResult makeBlockStructuredMesh(const Prepared& input,
                                              const BlockStructuredOptions& options) {
  BlockStructuredResult r;
  // Stages: the layout's (makeHexMesh: quantize … certify), then "refine" and the fine mesh's
  // "verify", "place", "improve", "certify", all on options.layout.progress.
  const core::ProgressSink& progress = options.layout.progress;
  core::Stopwatch watch;
  HexMeshOptions layoutOptions = options.layout;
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
  if (options.layout.improve) {
    stage.emplace(progress, "improve");
    r.improve = hex::improveHexMesh(r.mesh, input.map, input.tm, options.layout.improveOptions);
    r.seconds.improve = r.improve.seconds;
    r.quality = hex::measureQuality(r.mesh.mesh);
  } else {
    r.quality = r.placedQuality;
  }
  r.belowMinQuality = r.quality.below(options.layout.minQuality);
  stage.emplace(progress, "certify");
  r.certificate = hex::certifyMeshJacobians(r.mesh.mesh, options.layout.certificate);
  r.seconds.certify = r.certificate.seconds;
  r.certificateRequired = options.layout.minQuality > 0;
  stage.reset();
  return r;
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
