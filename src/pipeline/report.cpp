// The whole job's JSON report, shared by the CLI and the Python bindings.
#include "flexhex/pipeline/report.hpp"

#include <algorithm>

#include "flexhex/core/memory.hpp"
#include "flexhex/core/stopwatch.hpp"

namespace flexhex::pipeline {

void addPrepareReport(Json& j, const PrepareReport& report) {
  j["sanitized"] = report.sanitized;
  if (report.sanitized) {
    j["sanitize_residual_before"] = report.sanitize.residualBefore;
    j["sanitize_seconds"] = report.seconds.sanitize;
  }
  j["traced"] = report.traced;
  j["trace_seconds"] = report.seconds.trace;
  j["input_tets"] = report.inputTets;
  j["refined_tets"] = report.refinedTets;
  if (report.traced) j["toroidal_cuts"] = report.trace.toroidalCuts;
}

void addSearchReport(Json& j, const quant::QuantizationResult& r) {
  j["relax_trials"] = r.relaxTrials;
  j["relax_dropped"] = r.relaxDropped;
  j["objective_before_relax"] = r.objectiveBeforeRelax;
  j["cluster_branches"] = r.clusterBranches;
  j["cluster_branches_kept"] = r.clusterBranchesKept;
  j["arc_candidate"] = {{"run", r.arcCandidateRun}, {"taken", r.arcCandidateTaken}};
  j["coarsest_restarts"] = {{"run", r.coarsestRestarts}, {"taken", r.coarsestRestartTaken}};
  j["feature_objective"] = r.featureObjective;
}

Json qualityReport(const hex::HexQuality& q) {
  return {{"min_scaled_jacobian", q.minScaledJacobian},
          {"mean_scaled_jacobian", q.meanScaledJacobian},
          {"non_positive", q.nonPositive},
          {"below_0.3", q.below(0.3)}};
}

Json improveReport(const hex::ImproveReport& improve) {
  return {{"method", hex::untangleMethodName(improve.method)},
          {"sweeps", improve.sweeps},
          {"iterations", improve.iterations},
          {"epsilon_updates", improve.epsilonUpdates},
          {"anchored_runs", improve.anchoredRuns},
          {"escape_rounds", improve.escapeRounds},
          {"escapes_kept", improve.escapesKept},
          {"hit_cap", improve.hitCap},
          {"unrepairable", improve.unrepairable},
          {"notes", improve.notes},
          {"phases", improve.phases}};
}

Json certificateReport(const hex::MeshJacobianCertificate& c) {
  return {{"certified", c.certified},
          {"uncertified", c.uncertified},
          {"negative", c.negative},
          {"subdivided", c.subdivided},
          {"max_depth", c.maxDepth}};
}

namespace {

Json pointReport(const core::Vec3d& p) {
  return Json::array({p[0], p[1], p[2]});
}

}  // namespace

/// Distances relative to the input's bounding-box diagonal; the worst samples in object units.
Json surfaceDistanceReport(const hex::SurfaceDistance& d) {
  return {{"in_to_out", d.relative(d.inToOut.max)},
          {"out_to_in", d.relative(d.outToIn.max)},
          {"hausdorff", d.relative(d.hausdorff())},
          {"mean", d.relative(d.mean())},
          {"in_to_out_mean", d.relative(d.inToOut.mean)},
          {"out_to_in_mean", d.relative(d.outToIn.mean)},
          {"relative_to", "bbox diagonal"},
          {"diagonal", d.diagonal},
          {"worst_in_to_out",
           {{"at", pointReport(d.inToOut.worst)}, {"nearest", pointReport(d.inToOut.worstTarget)}}},
          {"worst_out_to_in",
           {{"at", pointReport(d.outToIn.worst)}, {"nearest", pointReport(d.outToIn.worstTarget)}}},
          {"input_triangles", d.inputTriangles},
          {"output_quads", d.outputQuads},
          {"samples", d.inToOut.samples + d.outToIn.samples}};
}

Json hexMeshReport(const Prepared& p, const HexMeshOptions& options, const HexMeshResult& job,
                   const HexMeshReportContext& context) {
  const quant::QuantizationResult& r = job.quantization;
  const mesh::HexMesh& mesh = job.mesh.mesh;
  const hex::ImproveReport& improve = job.improve;
  Json j;
  j["file"] = context.input;
  addPrepareReport(j, p.report);
  j["input_singular_curves"] = p.analysis.singularities.curves.size();
  j["output"] = context.output ? Json(*context.output) : Json(nullptr);
  j["mode"] = std::string(quant::toString(options.quantize.mode));
  j["objective_kind"] = std::string(quant::toString(options.quantize.objective));
  j["target"] = r.target;
  j["solver"] = r.solver;
  j["solver_status"] = r.solverStatus;
  j["objective"] = r.objective;
  j["d_feature"] = r.featureDistortion;
  j["d_arc"] = r.arcDistortion;
  j["lazy_iterations"] = r.lazyIterations;
  addSearchReport(j, r);
  j["constraints"] = r.constraints;
  j["arcs"] = r.q.size();
  j["zero_arcs"] = r.zeroArcs;
  j["hexes"] = mesh.numHexes();
  j["vertices"] = mesh.numVertices();
  j["verified"] = job.verification.ok();
  // The singularity structure of the result: hex edges by valence (interior 4 and boundary
  // 2 are regular).
  Json interior = Json::object(), boundary = Json::object();
  for (const auto& [valence, n] : job.verification.interiorValence)
    interior[std::to_string(valence)] = n;
  for (const auto& [valence, n] : job.verification.boundaryValence)
    boundary[std::to_string(valence)] = n;
  j["interior_edge_valence"] = interior;
  j["boundary_edge_valence"] = boundary;
  j["singular_curves"] = {{"all", job.verification.singularCurves},
                          {"interior", job.verification.interiorSingularCurves}};
  j["placed"] = qualityReport(job.placedQuality);
  j["quality"] = qualityReport(job.quality);
  j["improve_sweeps"] = improve.sweeps;
  j["improve"] = improveReport(improve);
  j["min_quality"] = options.minQuality;
  j["below_min_quality"] = job.belowMinQuality;
  j["jacobian_certificate"] = certificateReport(job.certificate);
  if (options.measureSurfaceDistance)
    j["surface_distance"] = surfaceDistanceReport(job.surfaceDistance);
  j["surface_fit"] = {{"enabled", options.fitSurface && options.improve},
                      {"candidates", job.surfaceFit.candidates},
                      {"moved", job.surfaceFit.moved},
                      {"rejected", job.surfaceFit.rejected},
                      {"reverted", job.surfaceFit.reverted},
                      {"reverted_because", job.surfaceFit.revertReason}};
  j["valid"] = job.valid();
  Json retries = Json::array();
  for (const MeshabilityRetry& m : job.meshabilityRetries)
    retries.push_back({{"refused_hexes", m.refusedHexes},
                       {"cut_rows", m.cutRows},
                       {"hexes", m.hexes},
                       {"valid", m.valid},
                       {"note", m.note}});
  j["meshability_retries"] = {{"limit", options.meshabilityRetries},
                              {"runs", std::move(retries)},
                              {"kept", job.meshabilityRetryKept}};
  j["seconds"] = {
      {"prepare", p.seconds},           {"quantize", job.seconds.quantize + job.seconds.verify},
      {"place", job.seconds.place},     {"improve", improve.seconds},
      {"surface_fit", job.seconds.fit}, {"certify", job.seconds.certify},
      {"surface", job.seconds.surface}, {"write", context.writeSeconds},
      {"total", context.totalSeconds}};
  j["peak_memory_bytes"] = core::peakMemoryBytes();
  return j;
}

Json blockStructuredReport(const Prepared& p, const BlockStructuredOptions& options,
                           const BlockStructuredResult& job,
                           const BlockStructuredReportContext& context) {
  const HexMeshResult& layout = job.layout;
  const auto fileOrNull = [](const std::optional<std::string>& f) {
    return f ? Json(*f) : Json(nullptr);
  };
  Json j;
  j["file"] = context.input;
  addPrepareReport(j, p.report);
  j["output"] = fileOrNull(context.output);
  j["layout_output"] = fileOrNull(context.layoutOutput);
  j["mode"] = std::string(quant::toString(options.layout.quantize.mode));
  j["objective_kind"] = std::string(quant::toString(options.layout.quantize.objective));
  j["block_structured"] = true;
  // The layout used; with a fallback (docs/design.md "Block-structured meshes") not the one
  // asked for, which is layout_target_requested, and layout_attempts says why.
  const bool coarsestUsed =
      context.layoutCoarsest && !job.attempts.empty() && job.attempts.back().layoutTarget == 0;
  j["layout_target"] = coarsestUsed ? Json("coarsest") : Json(layout.quantization.target);
  j["layout_target_requested"] =
      context.layoutCoarsest ? Json("coarsest") : Json(options.layout.quantize.targetHexes);
  j["layout_fallback"] = job.fellBack();
  // The kept layout's mode: a same-target rung can take a stricter one than `mode`.
  j["layout_mode"] = std::string(quant::toString(job.attempts.empty() ? options.layout.quantize.mode
                                                                      : job.attempts.back().mode));
  j["layout_at_requested_target"] = job.atRequestedTarget();
  j["layout_cuts"] = options.layoutCuts;
  j["layout_stricter_modes"] = options.stricterModes;
  j["layout_retries"] = options.layoutRetries;
  j["layout_rules"] = options.refinableLayout ? "refinable" : "chord";
  Json attempts = Json::array();
  for (const LayoutAttempt& a : job.attempts)
    attempts.push_back(
        {{"kind", std::string(toString(a.kind))},
         {"mode", std::string(quant::toString(a.mode))},
         {"cut_rows", a.cutRows},
         {"layout_target", a.layoutTarget > 0 ? Json(a.layoutTarget) : Json("coarsest")},
         {"layout_blocks", a.layoutBlocks},
         {"layout_valid", a.layoutValid},
         {"valid", a.valid},
         {"refusal", a.refusal}});
  j["layout_attempts"] = std::move(attempts);
  j["target"] = options.targetHexes;
  j["layout_solver"] = layout.quantization.solver;
  j["layout_objective"] = layout.quantization.objective;
  j["layout_zero_arcs"] = layout.quantization.zeroArcs;
  j["layout_blocks"] = job.layoutBlocks();
  j["layout_verified"] = layout.verification.ok();
  j["layout_quality"] = qualityReport(layout.quality);
  j["layout_valid"] = job.layoutValid();
  j["sheets"] = job.sheets.numSheets;
  j["sheet_scale"] = job.counts.scale;
  long maxCount = 0;
  for (long n : job.counts.n) maxCount = std::max(maxCount, n);
  j["max_sheet_count"] = maxCount;
  j["hexes"] = job.mesh.mesh.numHexes();
  j["vertices"] = job.mesh.mesh.numVertices();
  j["verified"] = job.fineVerification.ok();
  j["placed"] = qualityReport(job.placedQuality);
  j["quality"] = qualityReport(job.quality);
  j["improve_sweeps"] = job.improve.sweeps;
  j["improve"] = improveReport(job.improve);
  j["improve_interior_points"] = {{"tried", job.interiorPointsTried},
                                  {"kept", job.interiorPointsKept}};
  j["improve_dense"] = {
      {"tried", job.denseTried}, {"kept", job.denseKept}, {"hexes", job.denseHexes}};
  j["min_quality"] = options.layout.minQuality;
  j["below_min_quality"] = job.belowMinQuality;
  j["jacobian_certificate"] = certificateReport(job.certificate);
  j["valid"] = job.valid();
  j["seconds"] = {
      {"prepare", context.prepareSeconds}, {"attempts", job.totalSeconds},
      {"layout", job.seconds.layout},      {"refine", job.seconds.refine + job.seconds.verify},
      {"place", job.seconds.place},        {"improve", job.seconds.improve},
      {"write", context.writeSeconds},     {"total", context.totalSeconds}};
  j["peak_memory_bytes"] = core::peakMemoryBytes();
  return j;
}

}  // namespace flexhex::pipeline
