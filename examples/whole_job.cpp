// The whole job through the library, as a user's program would run it: generate an example
// map (a prism around one valence-3 singular edge), write and read it back as .hexex, analyse
// it, build its T-mesh, quantize it in flexible mode, build, untangle and certify the hex
// mesh, write it and print the report (JSON on stdout; a summary line on stderr).
//
//   whole_job [OUT_DIR] [TARGET]      (defaults: the current directory, 1000 hexes)
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <flexhex/flexhex.hpp>

namespace fx = flexhex;

int main(int argc, char** argv) {
  try {
    const std::filesystem::path dir = argc > 1 ? argv[1] : ".";
    const double target = argc > 2 ? std::stod(argv[2]) : 1000.0;
    fx::core::Stopwatch total;

    // 1. An exact seamless map with walls and features, written as .hexex.
    fx::generate::PrismOptions prism;
    prism.valence = 3;
    prism.withWalls = true;
    prism.withFeatures = true;
    const std::filesystem::path input = dir / "prism.hexex";
    fx::io::writeHexex(fx::generate::singularPrism(prism), input);

    // 2. Read, analyse (sanitize and trace if needed), T-mesh.
    const fx::pipeline::Prepared prepared = fx::pipeline::prepare(input);
    const fx::analysis::MapSummary summary =
        fx::analysis::summarize(prepared.map, prepared.analysis);
    std::clog << "input: " << summary.tets << " tets, " << summary.singularCurves
              << " singular curve(s); T-mesh: " << prepared.tm.blocks.size() << " blocks, "
              << prepared.tm.arcs.size() << " arcs\n";

    // 3. Quantize, verify, place, untangle, measure, certify.
    fx::pipeline::HexMeshOptions options;
    options.quantize.targetHexes = target;
    options.quantize.mode = fx::quant::SingularityMode::kFlexible;
    fx::quant::checkQuantizeOptions(options.quantize);
    const fx::pipeline::HexMeshResult job = fx::pipeline::makeHexMesh(prepared, options);

    // 4. Write the mesh with its per-hex quality, print the report the CLI prints.
    std::optional<std::string> written;
    fx::core::Stopwatch write;
    if (job.valid()) {
      const std::string output = (dir / "prism.vtu").string();
      fx::io::writeHexMesh(job.mesh.mesh, output, fx::io::HexMeshFormat::kVtu,
                           {{"scaled_jacobian", job.quality.scaledJacobian}});
      written = output;
    }
    const fx::pipeline::Json report = fx::pipeline::hexMeshReport(
        prepared, options, job, {input.string(), written, write.seconds(), total.seconds()});
    std::cout << report.dump(2) << '\n';
    return job.valid() ? 0 : 5;
  } catch (const fx::core::Error& e) {
    std::cerr << "whole_job: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "whole_job: " << e.what() << '\n';
    return 1;
  }
}
