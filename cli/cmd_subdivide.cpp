// flexhex subdivide IN -o OUT.hexex [--levels K] [--json]: every tet split into 8 at exact edge
// midpoints, walls and features with them (mesh/subdivide.hpp); input for scale benchmarks.
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/hexex_writer.hpp"
#include "flexhex/mesh/subdivide.hpp"
#include "option_checks.hpp"

namespace flexhex::cli {
namespace {

struct SubdivideCliOptions {
  std::string input;
  std::string output;
  int levels = 1;
  bool json = false;
  bool quiet = false;
};

ExitCode runSubdivide(const SubdivideCliOptions& o) {
  core::Stopwatch total, watch;
  const core::ProgressSink progress = progressSink(o.quiet);
  mesh::SeamlessMap map = [&] {
    const core::ProgressStage stage(progress, "read");
    return io::readHexex(o.input);
  }();
  const double readSeconds = watch.seconds();
  const std::size_t inputTets = map.mesh.numTets();
  const std::size_t inputWalls = map.walls.size();
  watch.restart();
  mesh::SubdivideOptions options;
  options.levels = o.levels;
  {
    const core::ProgressStage stage(progress, "subdivide");
    map = mesh::subdivide(map, options);
  }
  const double subdivideSeconds = watch.seconds();
  watch.restart();
  {
    const core::ProgressStage stage(progress, "write");
    io::writeHexex(map, o.output);
  }
  const double writeSeconds = watch.seconds();
  if (o.json) {
    Json j;
    j["file"] = o.input;
    j["output"] = o.output;
    j["levels"] = o.levels;
    j["input_tets"] = inputTets;
    j["tets"] = map.mesh.numTets();
    j["vertices"] = map.mesh.numVertices();
    j["input_wall_facets"] = inputWalls;
    j["wall_facets"] = map.walls.size();
    j["feature_vertices"] = map.features.vertices.size();
    j["feature_edges"] = map.features.edges.size();
    j["feature_faces"] = map.features.faces.size();
    j["seconds"] = {{"read", readSeconds},
                    {"subdivide", subdivideSeconds},
                    {"write", writeSeconds},
                    {"total", total.seconds()}};
    j["peak_memory_bytes"] = core::peakMemoryBytes();
    printJson(j);
  } else {
    std::cout << fmt::format("subdivided     {} → {} tets ({} level{}), {} → {} wall facets\n",
                             inputTets, map.mesh.numTets(), o.levels, o.levels == 1 ? "" : "s",
                             inputWalls, map.walls.size());
    std::cout << fmt::format("time           read {:.3f} s, subdivide {:.3f} s, write {:.3f} s\n",
                             readSeconds, subdivideSeconds, writeSeconds);
    std::cout << fmt::format("written        {}\n", o.output);
  }
  return ExitCode::kOk;
}

}  // namespace

void addSubdivideCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<SubdivideCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "subdivide",
      "Split every tet into 8 at exact edge midpoints (walls and features with them): the same "
      "map and T-mesh blocks on a finer mesh");
  cmd->add_option("file", options->input, "input .hexex file")->required();
  addOutputOption(cmd, options->output, "output .hexex file", true);
  cmd->add_option("--levels", options->levels, "rounds of 1:8 splitting (tets × 8^K), 1..8")
      ->check(finiteNumber(1, 8));
  cmd->add_flag("--json", options->json, "print one JSON object");
  addQuietFlag(cmd, options->quiet);
  cmd->callback([options, &selected] { selected = [options] { return runSubdivide(*options); }; });
}

}  // namespace flexhex::cli
