// flexhex info FILE [--json] [--vtk PREFIX] [--tolerance EPS]
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/io/analysis_vtk.hpp"
#include "flexhex/pipeline/map_info.hpp"
#include "option_checks.hpp"

namespace flexhex::cli {
namespace {

struct InfoOptions {
  std::string input;
  bool json = false;
  std::string vtkPrefix;
  double tolerance = -1;
  bool quiet = false;
};

std::string indexText(const std::map<int, std::size_t>& counts) {
  if (counts.empty()) return "none";
  std::string s;
  for (const auto& [index, n] : counts)
    s += fmt::format("{}{} index {}", s.empty() ? "" : ", ", n, pipeline::indexKey(index));
  return s;
}

ExitCode runInfo(const InfoOptions& o) {
  core::Stopwatch total;
  const pipeline::MapInfo info =
      pipeline::describeMap(o.input, {o.tolerance, progressSink(o.quiet)});
  const mesh::SeamlessMap& map = info.map;
  const analysis::MapAnalysis& analysis = info.analysis;
  const analysis::MapSummary& s = info.summary;
  const std::vector<std::string>& alignment = info.alignment;
  const double readSeconds = info.seconds.read;

  if (!o.vtkPrefix.empty()) io::writeAnalysisVtk(map, analysis, o.vtkPrefix);
  const double totalSeconds = total.seconds();

  if (o.json) {
    printJson(pipeline::infoReport(info, o.input, totalSeconds));
    return ExitCode::kOk;
  }

  std::cout << fmt::format("input          {} ({})\n", o.input,
                           map.exactSyntax ? "exact rationals" : "decimal parameters");
  std::cout << fmt::format(
      "mesh           {} vertices, {} tets, {} faces ({} boundary), {} edges, {} component(s)\n",
      s.vertices, s.tets, s.faces, s.boundaryFaces, s.edges, s.meshComponents);
  std::string euler;
  for (long chi : s.boundaryEuler) euler += fmt::format("{}{}", euler.empty() ? "" : ", ", chi);
  std::cout << fmt::format("boundary       {} component(s), Euler characteristic {}\n",
                           s.boundaryEuler.size(), euler);
  std::cout << fmt::format("param volume   {:.6g}\n", s.paramVolume.get_d());
  if (map.hasWallSection) {
    std::cout << fmt::format("walls          {} wall facets, {} blocks\n", s.wallFacets,
                             s.blocksFromWalls);
  } else {
    std::cout << "walls          none (plain .hexex)\n";
  }
  std::cout << fmt::format(
      "transitions    {} faces with a non-identity transition, {}\n", s.nonIdentityTransitions,
      analysis.transitions.isExact()
          ? std::string("exactly seamless")
          : fmt::format("seamless within {:.3g} (max residual)", s.maxSeamResidual));
  std::cout << fmt::format("singular edges interior: {}; boundary: {}\n",
                           indexText(s.singularInterior), indexText(s.singularBoundary));
  std::cout << fmt::format("singularities  {} curves, {} nodes\n", s.singularCurves,
                           s.singularNodes);
  std::cout << fmt::format(
      "features       {} vertices, {} edges, {} faces (explicit: {}, {}, {})\n", s.featureVertices,
      s.featureEdges, s.featureFaces, s.explicitFeatureVertices, s.explicitFeatureEdges,
      s.explicitFeatureFaces);
  std::cout << fmt::format("               {} feature curves, {} feature surfaces\n",
                           s.featureCurves, s.featureSurfaces);
  if (alignment.empty()) {
    std::cout << "alignment      ok\n";
  } else {
    std::cout << "alignment      PROBLEMS (later stages will refuse this map):\n";
    for (const std::string& p : alignment) std::cout << "                 " << p << '\n';
  }
  for (const std::string& w : info.read.warnings) std::cout << "warning        " << w << '\n';
  std::cout << fmt::format(
      "time           read {:.3f} s, transitions {:.3f} s, singularities {:.3f} s, features {:.3f} "
      "s, "
      "total {:.3f} s\n",
      readSeconds, analysis.seconds.transitions, analysis.seconds.singularities,
      analysis.seconds.features, totalSeconds);
  std::cout << fmt::format("memory         peak {:.1f} MiB\n",
                           static_cast<double>(core::peakMemoryBytes()) / (1 << 20));
  if (!o.vtkPrefix.empty()) std::cout << fmt::format("vtk            {}_*.vtk\n", o.vtkPrefix);
  return ExitCode::kOk;
}

}  // namespace

void addInfoCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand("info", "Read and analyse a .hexex seamless map");
  cmd->add_option("file", options->input, "input .hexex file")->required();
  cmd->add_flag("--json", options->json, "print one JSON object");
  addQuietFlag(cmd, options->quiet);
  cmd->add_option("--vtk", options->vtkPrefix, "write PREFIX_*.vtk files for ParaView")
      ->type_name("PREFIX");
  addToleranceOption(cmd, options->tolerance,
                     "such faces get the nearest rotation and are reported, not refused");
  cmd->callback([options, &selected] { selected = [options] { return runInfo(*options); }; });
}

}  // namespace flexhex::cli
