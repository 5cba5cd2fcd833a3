// flexhex trace FILE -o OUT.hexex [--json] [--no-sanitize] [--tolerance EPS]
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/hexex_writer.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "flexhex/trace/trace.hpp"
#include "option_checks.hpp"
#include "quantize_options.hpp"

namespace flexhex::cli {
namespace {

struct TraceCliOptions {
  std::string input;
  std::string output;
  bool json = false;
  bool quiet = false;
  pipeline::PrepareOptions prepare;  ///< sanitize, sanitizeOptions (retrace: always)
  double tolerance = -1;             ///< --tolerance (negative: not given)
};

ExitCode runTrace(const TraceCliOptions& o) {
  core::Stopwatch total, watch;
  pipeline::PrepareOptions prepare = o.prepare;
  prepare.progress = progressSink(o.quiet);
  mesh::SeamlessMap map = [&] {
    const core::ProgressStage stage(prepare.progress, "read");
    return io::readHexex(o.input);
  }();
  const double readSeconds = watch.seconds();
  // Like tmesh: an inexact map is sanitized first (unless --no-sanitize).
  applyTolerance(o.tolerance, prepare.sanitizeOptions);
  pipeline::PrepareReport prepared;
  const analysis::MapAnalysis analysis = pipeline::analyzeOrSanitize(map, prepare, prepared);
  const double analysisSeconds = prepared.seconds.analysis + prepared.seconds.sanitize;
  const trace::TraceResult traced = [&] {
    const core::ProgressStage stage(prepare.progress, "trace");
    return trace::traceMotorcycleComplex(map, analysis);
  }();
  watch.restart();
  {
    const core::ProgressStage stage(prepare.progress, "write");
    io::writeHexex(traced.map, o.output);
  }
  const double writeSeconds = watch.seconds();
  const trace::TraceReport& r = traced.report;
  if (o.json) {
    Json j;
    j["file"] = o.input;
    j["output"] = o.output;
    j["sanitized"] = prepared.sanitized;
    j["input_tets"] = r.inputTets;
    j["refined_tets"] = r.refinedTets;
    j["edge_splits"] = r.edgeSplits;
    j["wall_facets"] = r.wallFaces;
    j["seed_facets"] = r.seedFaces;
    j["fronts"] = r.frontsPopped;
    j["fronts_stopped"] = r.frontsStopped;
    j["toroidal_cuts"] = r.toroidalCuts;
    j["blocks"] = r.blocks;
    j["seconds"] = {{"read", readSeconds},
                    {"analysis", analysisSeconds},
                    {"trace", r.seconds},
                    {"write", writeSeconds},
                    {"total", total.seconds()}};
    j["peak_memory_bytes"] = core::peakMemoryBytes();
    printJson(j);
  } else {
    std::cout << prepareText(prepared);
    std::cout << fmt::format("traced         {} blocks, {} wall facets ({} toroidal cuts)\n",
                             r.blocks, r.wallFaces, r.toroidalCuts);
    std::cout << fmt::format("refined        {} → {} tets ({} edge splits)\n", r.inputTets,
                             r.refinedTets, r.edgeSplits);
    std::cout << fmt::format("time           read {:.3f} s, analysis {:.3f} s, trace {:.3f} s\n",
                             readSeconds, analysisSeconds, r.seconds);
    std::cout << fmt::format("written        {}\n", o.output);
  }
  return ExitCode::kOk;
}

}  // namespace

void addTraceCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<TraceCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "trace", "Trace the motorcycle complex from scratch and write the refined map with walls");
  cmd->add_option("file", options->input, "input .hexex file (its walls are ignored)")->required();
  addOutputOption(cmd, options->output, "output .hexex file with walls and features", true);
  cmd->add_flag("--json", options->json, "print one JSON object");
  addQuietFlag(cmd, options->quiet);
  addSanitizeOptions(cmd, options->prepare, options->tolerance);
  cmd->callback([options, &selected] { selected = [options] { return runTrace(*options); }; });
}

}  // namespace flexhex::cli
