// flexhex sanitize IN -o OUT.hexex [--json]: make an approximately seamless map exact.
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "flexhex/pipeline/file_jobs.hpp"
#include "option_checks.hpp"
#include "quantize_options.hpp"

namespace flexhex::cli {
namespace {

struct SanitizeCliOptions {
  std::string input;
  std::string output;
  bool json = false;
  sanitize::SanitizeOptions sanitize;
  double tolerance = -1;  ///< --tolerance (negative: not given)
  double snapTolerance = sanitize::SanitizeOptions{}.coincidentTolerance;
  bool quiet = false;
};

ExitCode runSanitize(const SanitizeCliOptions& o) {
  sanitize::SanitizeOptions options = o.sanitize;
  applyTolerance(o.tolerance, options);
  options.coincidentTolerance = o.snapTolerance;
  options.roundTolerance = o.snapTolerance;
  // Throws (exit 4) before anything is written if the map cannot be made exact.
  const pipeline::SanitizeFileResult result =
      pipeline::sanitizeFile(o.input, o.output, options, progressSink(o.quiet));
  const sanitize::SanitizeReport& r = result.report;
  if (o.json) {
    printJson(pipeline::sanitizeReport(result, o.input, o.output));
    return ExitCode::kOk;
  }
  if (!r.changed) {
    std::cout << fmt::format("{} is exactly seamless and aligned: written unchanged to {}\n",
                             o.input, o.output);
    return ExitCode::kOk;
  }
  std::cout << fmt::format(
      "sanitized {} -> {}: residual {:.3g} (relative {:.3g}) -> 0, {} faces snapped, {} seam "
      "faces, {} edges aligned, {} feature faces made planar, max displacement {:.3g}, {} walls "
      "dropped, {:.3f} s\n",
      o.input, o.output, r.residualBefore, r.relativeResidualBefore, r.facesSnapped, r.seamFaces,
      r.edgesAligned, r.featureFacesMadePlanar, r.maxDisplacement, r.wallsDropped, r.seconds);
  return ExitCode::kOk;
}

}  // namespace

void addSanitizeCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<SanitizeCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sanitize",
      "Make an approximately seamless map exactly seamless and aligned (exit 4 if too far)");
  cmd->add_option("input", options->input, "input .hexex file")->required();
  addOutputOption(cmd, options->output, "output .hexex file (exact rationals)", true);
  cmd->add_flag("--json", options->json, "print the report as JSON");
  addQuietFlag(cmd, options->quiet);
  cmd->add_option("--max-residual", options->sanitize.maxRelativeResidual,
                  "largest accepted seam residual relative to the face size")
      ->check(nonNegativeNumber());
  cmd->add_option("--max-deviation", options->sanitize.maxAlignmentDeviation,
                  "largest accepted deviation of singular/feature elements from their axis")
      ->check(nonNegativeNumber());
  cmd->add_option("--snap-tolerance", options->snapTolerance,
                  fmt::format("coordinates of a tet equal up to T (relative to the parameter "
                              "scale) are made equal and free values rounded to the coarsest "
                              "dyadic within T (default {:g}; 0: the plain 2^-40 grid)",
                              options->sanitize.coincidentTolerance))
      ->check(finiteNumber(0, 1e-3));
  addToleranceOption(cmd, options->tolerance,
                     fmt::format("such faces are snapped whatever their size relative to the "
                                 "face (otherwise --max-residual, or {:g} of the parameter scale)",
                                 options->sanitize.absoluteTolerance));
  cmd->callback([options, &selected] { selected = [options] { return runSanitize(*options); }; });
}

}  // namespace flexhex::cli
