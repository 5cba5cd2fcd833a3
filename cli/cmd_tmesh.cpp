// flexhex tmesh FILE [--json] [--validate] [--vtk PREFIX] [--scale S]
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/tmesh_vtk.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "flexhex/tmesh/tmesh_summary.hpp"
#include "flexhex/tmesh/validate.hpp"
#include "option_checks.hpp"

namespace flexhex::cli {
namespace {

struct TMeshOptions {
  std::string input;
  bool json = false;
  bool validate = false;
  std::string vtkPrefix;
  double scale = 1.0;
};

ExitCode runTMesh(const TMeshOptions& o) {
  core::Stopwatch total, watch;
  const mesh::SeamlessMap map = io::readHexex(o.input);
  const double readSeconds = watch.seconds();
  watch.restart();
  const analysis::MapAnalysis analysis = analysis::analyzeMap(map);
  const double analysisSeconds = watch.seconds();
  if (!map.hasWallSection) {
    throw core::Error(core::ErrorCode::kUnsupported,
                      "the file has no wall facets; tracing the motorcycle complex from scratch is "
                      "not implemented yet",
                      {o.input, 0});
  }
  watch.restart();
  const tmesh::TMesh tm = tmesh::buildFromWalls(map, analysis);
  const double buildSeconds = watch.seconds();
  double validateSeconds = 0;
  tmesh::ValidationReport report;
  if (o.validate) {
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
    j["seconds"] = {{"read", readSeconds},
                    {"analysis", analysisSeconds},
                    {"tmesh", buildSeconds},
                    {"validate", validateSeconds},
                    {"total", total.seconds()}};
    j["peak_memory_bytes"] = core::peakMemoryBytes();
    printJson(j);
  } else {
    std::string sing;
    for (const auto& [index, n] : s.singularArcs)
      sing += fmt::format("{}{} index {:+d}", sing.empty() ? "" : ", ", n, index);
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
  CLI::App* cmd =
      app.add_subcommand("tmesh", "Build the T-mesh (motorcycle complex) from the file's walls");
  cmd->add_option("file", options->input, "input .hexex file with wall facets")->required();
  cmd->add_flag("--json", options->json, "print one JSON object");
  cmd->add_flag("--validate", options->validate,
                "check every T-mesh invariant (exit code 5 if one fails)");
  cmd->add_option("--vtk", options->vtkPrefix, "write PREFIX_*.vtk files for ParaView");
  cmd->add_option("--scale", options->scale,
                  "multiply arc lengths by this factor for the length statistics")
      ->check(positiveNumber());
  cmd->callback([options, &selected] { selected = [options] { return runTMesh(*options); }; });
}

}  // namespace flexhex::cli
