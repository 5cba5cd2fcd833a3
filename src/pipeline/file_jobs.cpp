// sanitize and trace as file-to-file jobs, with their reports.
#include "flexhex/pipeline/file_jobs.hpp"

#include "flexhex/core/memory.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/hexex_writer.hpp"

namespace flexhex::pipeline {

SanitizeFileResult sanitizeFile(const std::filesystem::path& input,
                                const std::filesystem::path& output,
                                const sanitize::SanitizeOptions& options,
                                const core::ProgressSink& progress) {
  core::Stopwatch total, watch;
  SanitizeFileResult r;
  const mesh::SeamlessMap map = [&] {
    const core::ProgressStage stage(progress, "read");
    return io::readHexex(input);
  }();
  r.tets = map.mesh.numTets();
  r.readSeconds = watch.seconds();
  sanitize::SanitizeResult result = [&] {
    const core::ProgressStage stage(progress, "sanitize");
    return sanitize::sanitizeMap(map, options);
  }();
  r.report = result.report;
  watch.restart();
  {
    const core::ProgressStage stage(progress, "write");
    io::writeHexex(result.map, output);
  }
  r.writeSeconds = watch.seconds();
  r.totalSeconds = total.seconds();
  return r;
}

Json sanitizeReport(const SanitizeFileResult& f, const std::string& input,
                    const std::string& output) {
  const sanitize::SanitizeReport& r = f.report;
  Json j;
  j["file"] = input;
  j["output"] = output;
  j["sanitized"] = r.changed;
  j["tets"] = f.tets;
  j["residual_before"] = r.residualBefore;
  j["relative_residual_before"] = r.relativeResidualBefore;
  j["residual_after"] = r.residualAfter;
  j["max_displacement"] = r.maxDisplacement;
  j["faces_snapped"] = r.facesSnapped;
  j["seam_faces"] = r.seamFaces;
  j["edges_aligned"] = r.edgesAligned;
  j["feature_faces_made_planar"] = r.featureFacesMadePlanar;
  j["unknowns"] = r.unknowns;
  j["rank"] = r.rank;
  j["pinned_classes"] = r.pinnedClasses;
  j["walls_dropped"] = r.wallsDropped;
  j["coincidences"] = r.coincidences;
  j["values_rounded"] = r.valuesRounded;
  j["snap_exempt_tets"] = r.snapExemptTets;
  j["seconds"] = {{"read", f.readSeconds},
                  {"sanitize", r.seconds},
                  {"sanitize_snap", r.snapSeconds},
                  {"sanitize_constraints", r.constraintSeconds},
                  {"sanitize_solve", r.solveSeconds},
                  {"sanitize_verify", r.verifySeconds},
                  {"write", f.writeSeconds},
                  {"total", f.totalSeconds}};
  return j;
}

TraceFileResult traceFile(const std::filesystem::path& input, const std::filesystem::path& output,
                          const PrepareOptions& options) {
  core::Stopwatch total, watch;
  TraceFileResult r;
  mesh::SeamlessMap map = [&] {
    const core::ProgressStage stage(options.progress, "read");
    return io::readHexex(input);
  }();
  r.readSeconds = watch.seconds();
  const analysis::MapAnalysis analysis = analyzeOrSanitize(map, options, r.prepared);
  r.analysisSeconds = r.prepared.seconds.analysis + r.prepared.seconds.sanitize;
  trace::TraceResult traced = [&] {
    const core::ProgressStage stage(options.progress, "trace");
    return trace::traceMotorcycleComplex(map, analysis, options.trace);
  }();
  r.trace = traced.report;
  watch.restart();
  {
    const core::ProgressStage stage(options.progress, "write");
    io::writeHexex(traced.map, output);
  }
  r.writeSeconds = watch.seconds();
  r.totalSeconds = total.seconds();
  return r;
}

Json traceReport(const TraceFileResult& f, const std::string& input, const std::string& output) {
  const trace::TraceReport& r = f.trace;
  Json j;
  j["file"] = input;
  j["output"] = output;
  j["sanitized"] = f.prepared.sanitized;
  j["input_tets"] = r.inputTets;
  j["refined_tets"] = r.refinedTets;
  j["edge_splits"] = r.edgeSplits;
  j["wall_facets"] = r.wallFaces;
  j["seed_facets"] = r.seedFaces;
  j["fronts"] = r.frontsPopped;
  j["fronts_stopped"] = r.frontsStopped;
  j["toroidal_cuts"] = r.toroidalCuts;
  j["blocks"] = r.blocks;
  j["seconds"] = {{"read", f.readSeconds},
                  {"analysis", f.analysisSeconds},
                  {"trace", r.seconds},
                  {"write", f.writeSeconds},
                  {"total", f.totalSeconds}};
  j["peak_memory_bytes"] = core::peakMemoryBytes();
  return j;
}

}  // namespace flexhex::pipeline
