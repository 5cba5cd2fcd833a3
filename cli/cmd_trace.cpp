// flexhex trace FILE -o OUT.hexex [--json] [--no-sanitize] [--tolerance EPS]
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "flexhex/pipeline/file_jobs.hpp"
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
  pipeline::PrepareOptions prepare = o.prepare;
  prepare.progress = progressSink(o.quiet);
  // Like tmesh: an inexact map is sanitized first (unless --no-sanitize).
  applyTolerance(o.tolerance, prepare.sanitizeOptions);
  const pipeline::TraceFileResult result = pipeline::traceFile(o.input, o.output, prepare);
  const trace::TraceReport& r = result.trace;
  if (o.json) {
    printJson(pipeline::traceReport(result, o.input, o.output));
  } else {
    std::cout << prepareText(result.prepared);
    std::cout << fmt::format("traced         {} blocks, {} wall facets ({} toroidal cuts)\n",
                             r.blocks, r.wallFaces, r.toroidalCuts);
    std::cout << fmt::format("refined        {} → {} tets ({} edge splits)\n", r.inputTets,
                             r.refinedTets, r.edgeSplits);
    std::cout << fmt::format("time           read {:.3f} s, analysis {:.3f} s, trace {:.3f} s\n",
                             result.readSeconds, result.analysisSeconds, r.seconds);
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
