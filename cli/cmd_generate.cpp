// flexhex generate KIND -o FILE: exact seamless maps of simple analytic shapes.
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "flexhex/generate/quad_layout.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/io/hexex_writer.hpp"
#include "option_checks.hpp"

namespace flexhex::cli {
namespace {

struct GenerateOptions {
  std::string kind;
  std::string output;
  std::vector<int> size{1, 1, 1};
  std::string scale = "1";
  int valence = 3;
  std::vector<int> pair{3, 5};
  int tunnels = 1;
  int arm = 3;
  int side = 2;
  int height = 2;
  int subdivision = 1;
  bool walls = false;
  bool features = false;
  bool rows = false;
  std::vector<int> planesU, planesV, planesW;
};

ExitCode runGenerate(const GenerateOptions& o) {
  mesh::SeamlessMap map;
  if (o.kind == "box") {
    generate::BoxOptions b;
    b.nx = o.size[0];
    b.ny = o.size[1];
    b.nz = o.size[2];
    const std::optional<core::Rational> scale = core::parseRational(o.scale);
    if (!scale)
      throw core::Error(core::ErrorCode::kInvalidArgument, "--scale is not a number: " + o.scale);
    // Parameters are scale · position and the reader needs each to fit a double: refuse what
    // would write a file flexhex cannot read back (e.g. --scale 1e400).
    if (abs(*scale) > core::Rational(1e300))
      throw core::Error(core::ErrorCode::kInvalidArgument,
                        "--scale is too large (at most 1e300): " + o.scale);
    b.scale = *scale;
    b.withWalls = o.walls || !o.planesU.empty() || !o.planesV.empty() || !o.planesW.empty();
    b.wallPlanesU = o.planesU;
    b.wallPlanesV = o.planesV;
    b.wallPlanesW = o.planesW;
    b.withFeatures = o.features;
    map = generate::box(b);
  } else if (o.kind == "pair" || o.kind == "tunnels" || o.kind == "bent-bar" || o.kind == "ring") {
    generate::ExtrusionOptions e;
    e.side = o.side;
    e.height = o.height;
    e.subdivision = o.subdivision;
    e.withWalls = o.walls || o.rows;
    e.wallsAtConstU = !o.rows;
    e.withFeatures = o.features;
    const generate::QuadLayout layout = o.kind == "pair"
                                            ? generate::singularPairLayout(o.pair[0], o.pair[1])
                                        : o.kind == "tunnels" ? generate::tunnelsLayout(o.tunnels)
                                        : o.kind == "ring"    ? generate::ringLayout()
                                                              : generate::bentBarLayout(o.arm);
    map = generate::extrudeQuadLayout(layout, e);
  } else {
    generate::PrismOptions p;
    p.valence = o.valence;
    p.side = o.side;
    p.height = o.height;
    p.subdivision = o.subdivision;
    p.withWalls = o.walls;
    p.withFeatures = o.features;
    map = generate::singularPrism(p);
  }
  io::writeHexex(map, o.output);
  std::cout << fmt::format("wrote {}: {} vertices, {} tets, {} wall facets ({})\n", o.output,
                           map.mesh.numVertices(), map.mesh.numTets(), map.walls.size(),
                           map.source);
  return ExitCode::kOk;
}

}  // namespace

void addGenerateCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<GenerateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "generate",
      "Write an exact seamless map of a simple shape (box, prism, pair, tunnels, ring, bent-bar)");
  cmd->add_option("kind", options->kind,
                  "box: identity map of an axis-aligned box; prism: k sectors around "
                  "one interior singular edge (valence k); pair: two interior singular edges of "
                  "valences A and B (--pair A B), two polygons glued along an edge and extruded; "
                  "tunnels: a slab with N tunnels (--tunnels N, genus N); ring: a solid square "
                  "torus of four blocks, no interior singularity; bent-bar: a bar bent "
                  "into a C whose ends face each other across a one-cell gap (--arm L)")
      ->required()
      ->check(CLI::IsMember({"box", "prism", "pair", "tunnels", "bent-bar", "ring"}));
  addOutputOption(cmd, options->output, "output .hexex file", true);
  cmd->add_option("--size", options->size, "box: cells along x y z")
      ->expected(3)
      ->check(positiveNumber());
  cmd->add_option("--scale", options->scale,
                  "box: parameter = scale · position (rational, e.g. 3/2)");
  cmd->add_option("--wall-planes-u", options->planesU,
                  "box: interior wall planes u = c (implies --walls)");
  cmd->add_option("--wall-planes-v", options->planesV,
                  "box: interior wall planes v = c (implies --walls)");
  cmd->add_option("--wall-planes-w", options->planesW,
                  "box: interior wall planes w = c (implies --walls)");
  cmd->add_option("--valence", options->valence, "prism: valence of the central edge (3..6)")
      ->check(finiteNumber(3, 6));
  cmd->add_option("--pair", options->pair, "pair: the two valences (3..6 each)")
      ->expected(2)
      ->check(finiteNumber(3, 6));
  cmd->add_option("--tunnels", options->tunnels, "tunnels: number of tunnels (1..100)")
      ->check(finiteNumber(1, 100));
  cmd->add_option("--arm", options->arm, "bent-bar: cells between the bends (1..100)")
      ->check(finiteNumber(1, 100));
  cmd->add_option("--side", options->side, "prism: sector size; pair, tunnels, bent-bar: quad size")
      ->check(positiveNumber());
  cmd->add_option("--height", options->height, "prism, pair, tunnels, bent-bar: height")
      ->check(positiveNumber());
  cmd->add_option("--subdivision", options->subdivision,
                  "prism, pair, tunnels, bent-bar: grid cells per unit length")
      ->check(positiveNumber());
  cmd->add_flag("--walls", options->walls,
                "write motorcycle-complex walls (box faces / sector sides / quad sides)");
  cmd->add_flag("--rows", options->rows,
                "tunnels, bent-bar: walls only between grid rows (implies --walls): blocks are "
                "whole rows, so tunnels and gaps are bounded by few, long blocks");
  cmd->add_flag("--features", options->features, "mark feature vertices, edges and faces");
  cmd->callback([options, &selected] { selected = [options] { return runGenerate(*options); }; });
}

}  // namespace flexhex::cli
