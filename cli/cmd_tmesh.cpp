// flexhex tmesh FILE [--json] [--validate] [--retrace] [--vtk PREFIX] [--scale S]
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/tmesh_vtk.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "flexhex/pipeline/report.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "flexhex/tmesh/tmesh_summary.hpp"
#include "flexhex/tmesh/validate.hpp"
#include "option_checks.hpp"
#include "quantize_options.hpp"

namespace flexhex::cli {
namespace {

struct TMeshOptions {
  std::string input;
  bool json = false;
  bool quiet = false;
  bool validate = false;
  pipeline::PrepareOptions prepare;
  double tolerance = -1;  ///< --tolerance (negative: not given)
  std::string vtkPrefix;
  double scale = 1.0;
};

/// Blocks implied by the file's own walls, for comparison with traced ones (-1 if none or
/// if they do not form a T-mesh).
long fileBlocks(const std::string& input) {
  const mesh::SeamlessMap map = io::readHexex(input);
  if (!pipeline::hasWalls(map)) return -1;
  try {
    return static_cast<long>(tmesh::buildFromWalls(map, analysis::analyzeMap(map)).blocks.size());
  } catch (const core::Error&) {
    return -1;
  }
}

ExitCode runTMesh(const TMeshOptions& o) {
  core::Stopwatch total, watch;
  pipeline::PrepareOptions prepareOptions = o.prepare;
  applyTolerance(o.tolerance, prepareOptions.sanitizeOptions);
  prepareOptions.progress = progressSink(o.quiet);
  const pipeline::Prepared prepared =
      pipeline::prepare(std::filesystem::path(o.input), prepareOptions);
  const mesh::SeamlessMap& map = prepared.map;
  const analysis::MapAnalysis& analysis = prepared.analysis;
  const tmesh::TMesh& tm = prepared.tm;
  const pipeline::PrepareReport& pr = prepared.report;
  const long blocksFromFile = o.prepare.retrace ? fileBlocks(o.input) : -1;
  const double readSeconds = pr.seconds.read, analysisSeconds = pr.seconds.analysis,
               buildSeconds = pr.seconds.tmesh;
  double validateSeconds = 0;
  tmesh::ValidationReport report;
  if (o.validate) {
    const core::ProgressStage stage(prepareOptions.progress, "validate");
    watch.restart();
    report = tmesh::validate(map, analysis, tm);
    validateSeconds = watch.seconds();
  }
  const tmesh::TMeshSummary s = tmesh::summarize(tm, o.scale);
  if (!o.vtkPrefix.empty()) io::writeTMeshVtk(map, tm, o.vtkPrefix, o.scale);

  Json singular = Json::object();
  for (const auto& [index, n] : s.singularArcs)
    singular[index > 0 ? "+" + std::to_string(index) : std::to_string(index)] = n;
  if (o.json) {
    Json j;
    j["file"] = o.input;
    pipeline::addPrepareReport(j, pr);
    if (blocksFromFile >= 0) j["file_blocks"] = blocksFromFile;
    j["nodes"] = s.nodes;
    j["arcs"] = s.arcs;
    j["patches"] = s.patches;
    j["blocks"] = s.blocks;
    j["toroidal_blocks"] = s.toroidalBlocks;
    j["selfadjacent_blocks"] = s.selfAdjacentBlocks;
    j["closed_arcs_split"] = s.closedArcsSplit;
    j["singular_arcs"] = singular;
    j["feature_arcs"] = s.featureArcs;
    j["feature_patches"] = s.featurePatches;
    j["boundary_patches"] = s.boundaryPatches;
    j["feature_nodes"] = s.featureNodes;
    j["singular_nodes"] = s.singularNodes;
    j["tjunction_nodes"] = s.tJunctionNodes;
    j["scale"] = o.scale;
    j["arc_length"] = {{"min", s.minLength}, {"median", s.medianLength}, {"max", s.maxLength}};
    j["slim_arcs"] = s.slimArcs;
    if (o.validate) {
      j["valid"] = report.ok();
      j["problems"] = report.problems;
    } else {
      j["valid"] = nullptr;
    }
    j["seconds"] = {{"read", readSeconds},         {"analysis", analysisSeconds},
                    {"trace", pr.seconds.trace},   {"tmesh", buildSeconds},
                    {"validate", validateSeconds}, {"total", total.seconds()}};
    j["peak_memory_bytes"] = core::peakMemoryBytes();
    printJson(j);
  } else {
    std::string sing;
    for (const auto& [index, n] : s.singularArcs)
      sing += fmt::format("{}{} index {:+d}", sing.empty() ? "" : ", ", n, index);
    std::cout << prepareText(pr);
    if (blocksFromFile >= 0) std::cout << fmt::format("file walls     {} blocks\n", blocksFromFile);
    std::cout << fmt::format("T-mesh         {} nodes, {} arcs, {} patches, {} blocks\n", s.nodes,
                             s.arcs, s.patches, s.blocks);
    std::cout << fmt::format("arcs           singular: {}; feature: {}\n",
                             sing.empty() ? "none" : sing, s.featureArcs);
    std::cout << fmt::format("patches        {} on the boundary, {} on feature surfaces\n",
                             s.boundaryPatches, s.featurePatches);
    std::cout << fmt::format("nodes          {} feature, {} singular, {} T-junctions\n",
                             s.featureNodes, s.singularNodes, s.tJunctionNodes);
    std::cout << fmt::format(
        "hard cases     {} toroidal, {} self-adjacent blocks, {} closed arcs split\n",
        s.toroidalBlocks, s.selfAdjacentBlocks, s.closedArcsSplit);
    std::cout << fmt::format(
        "arc length     min {:.4g}, median {:.4g}, max {:.4g} (scale {}); {} slim arcs (< 0.5)\n",
        s.minLength, s.medianLength, s.maxLength, o.scale, s.slimArcs);
    if (o.validate) {
      std::cout << (report.ok()
                        ? "validation     ok\n"
                        : fmt::format("validation     FAILED, {} problem(s):\n", report.count));
      for (const std::string& p : report.problems) std::cout << "                 " << p << '\n';
    }
    std::cout << fmt::format(
        "time           read {:.3f} s, analysis {:.3f} s, T-mesh {:.3f} s, validate {:.3f} s\n",
        readSeconds, analysisSeconds, buildSeconds, validateSeconds);
    if (!o.vtkPrefix.empty()) std::cout << fmt::format("vtk            {}_*.vtk\n", o.vtkPrefix);
  }
  return report.ok() ? ExitCode::kOk : ExitCode::kValidation;
}

}  // namespace

void addTMeshCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<TMeshOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tmesh", "Build the T-mesh (motorcycle complex) from the file's walls, or traced");
  cmd->add_option("file", options->input, "input .hexex file (walls are traced if it has none)")
      ->required();
  cmd->add_flag("--json", options->json, "print one JSON object");
  addQuietFlag(cmd, options->quiet);
  cmd->add_flag("--validate", options->validate,
                "check every T-mesh invariant (exit code 5 if one fails)");
  addPrepareOptions(cmd, options->prepare, options->tolerance);
  cmd->add_option("--vtk", options->vtkPrefix, "write PREFIX_*.vtk files for ParaView")
      ->type_name("PREFIX");
  cmd->add_option("--scale", options->scale,
                  "parameter-space lengths are multiplied by S (as quantize scales them for a "
                  "target): arc lengths l·S for the statistics and the slim-arc count")
      ->check(positiveNumber());
  cmd->callback([options, &selected] { selected = [options] { return runTMesh(*options); }; });
}

}  // namespace flexhex::cli
