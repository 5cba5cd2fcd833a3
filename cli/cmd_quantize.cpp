// flexhex quantize FILE [--target N | --coarsest] [--mode fixed] [--objective arc]
//                       [--solver isp|exact] [--time-limit S] [--json] [-o Q.txt]
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/hex/verify.hpp"
#include "flexhex/io/text_file.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "flexhex/pipeline/report.hpp"
#include "flexhex/quant/quantize.hpp"
#include "option_checks.hpp"
#include "quantize_options.hpp"

namespace flexhex::cli {
namespace {

struct QuantizeCommandOptions : QuantizeCliOptions {
  bool json = false;
  bool quiet = false;
  bool verify = true;
  std::string out;
};

ExitCode runQuantize(const QuantizeCommandOptions& o) {
  core::Stopwatch total, watch;
  const core::ProgressSink progress = progressSink(o.quiet);
  quant::QuantizeOptions qo = toQuantizeOptions(o);  // checked before any allocation
  qo.progress = progress;
  pipeline::PrepareOptions po = toPrepareOptions(o);
  po.progress = progress;
  const pipeline::Prepared prepared = pipeline::prepare(std::filesystem::path(o.input), po);
  const mesh::SeamlessMap& map = prepared.map;
  const tmesh::TMesh& tm = prepared.tm;
  const double prepareSeconds = watch.seconds();
  const quant::QuantizationResult r = [&] {
    const core::ProgressStage stage(progress, "quantize");
    return quant::quantize(map, tm, qo);
  }();
  hex::HexVerification verification;
  double verifySeconds = 0;
  if (o.verify) {
    const core::ProgressStage stage(progress, "verify");
    core::Stopwatch vw;
    verification = hex::verifyQuantization(map, tm, r.q, pipeline::verifyOptionsFor(qo));
    verifySeconds = vw.seconds();
  }

  if (!o.out.empty()) {
    const core::ProgressStage stage(progress, "write");
    io::writeFileAtomically(o.out, [&](std::ostream& out) {
      out << "# arc q length_scaled\n";
      for (core::ArcId a : r.q.ids())
        out << a << ' ' << r.q[a] << ' '
            << fmt::format("{:.6g}", tm.arcs[a].length.get_d() * r.scale) << '\n';
    });
  }

  Json byKind = Json::object();
  for (const auto& [kind, n] : r.constraintsByKind) byKind[std::string(quant::toString(kind))] = n;
  if (o.json) {
    Json j;
    j["file"] = o.input;
    pipeline::addPrepareReport(j, prepared.report);
    j["input_singular_curves"] = prepared.analysis.singularities.curves.size();
    j["mode"] = o.mode;
    j["index_bounds"] = o.indexBounds;
    j["vertex_rule"] = qo.vertexRule;
    j["objective_kind"] = o.objective;
    j["solver"] = r.solver;
    j["solver_status"] = r.solverStatus;
    j["target"] = r.target;
    j["coarsest"] = qo.coarsest;
    if (qo.coarsest) {
      Json runs = Json::array();
      for (const auto& [t, h] : r.coarsestRuns) runs.push_back({{"target", t}, {"hexes", h}});
      j["coarsest_runs"] = runs;
    }
    j["scale"] = r.scale;
    j["hexes"] = r.hexes;
    j["objective"] = r.objective;
    j["d_feature"] = r.featureDistortion;
    j["d_arc"] = r.arcDistortion;
    j["feature_paths"] = r.featurePaths;
    j["thickness_paths"] = r.thicknessPaths;
    j["lower_bound"] = std::isfinite(r.lowerBound) ? Json(r.lowerBound) : Json(nullptr);
    j["lazy_iterations"] = r.lazyIterations;
    pipeline::addSearchReport(j, r);
    j["constraints"] = r.constraints;
    j["constraints_by_kind"] = byKind;
    j["arcs"] = r.q.size();
    j["zero_arcs"] = r.zeroArcs;
    j["seconds"] = r.seconds;
    j["seconds_detail"] = {{"prepare", prepareSeconds},
                           {"solve", r.solveSeconds},
                           {"check", r.checkSeconds},
                           {"total", total.seconds()}};
    if (o.verify) {
      j["verified"] = verification.ok();
      j["verify_problems"] = verification.problems;
      Json valence = Json::object();
      for (const auto& [v, n] : verification.interiorValence) valence[std::to_string(v)] = n;
      j["interior_edge_valence"] = valence;
      j["input_out_of_bounds_edges"] = verification.inputOutOfBoundsEdges;
      j["singular_curves"] = {{"all", verification.singularCurves},
                              {"interior", verification.interiorSingularCurves}};
      j["seconds_detail"]["verify"] = verifySeconds;
    } else {
      j["verified"] = nullptr;
    }
    j["peak_memory_bytes"] = core::peakMemoryBytes();
    printJson(j);
  } else {
    std::cout << prepareText(prepared.report);
    std::cout << fmt::format("quantization   {} hexes for target {} (scale {:.4g})\n", r.hexes,
                             r.target, r.scale);
    std::cout << fmt::format("objective      {:.6g} ({} objective, solver {} → {})\n", r.objective,
                             o.objective, r.solver, r.solverStatus);
    std::cout << fmt::format(
        "distortion     d_feature {:.6g} over {} feature and {} thickness paths, d_arc {:.6g} "
        "({} singularities)\n",
        r.featureDistortion, r.featurePaths, r.thicknessPaths, r.arcDistortion, o.mode);
    std::cout << fmt::format("arcs           {} arcs, {} of them zero\n", r.q.size(), r.zeroArcs);
    std::cout << fmt::format("constraints    {} after {} lazy iteration(s): {}\n", r.constraints,
                             r.lazyIterations, byKind.dump());
    std::cout << fmt::format(
        "time           prepare {:.3f} s, solve {:.3f} s, checks {:.3f} s, total {:.3f} s\n",
        prepareSeconds, r.solveSeconds, r.checkSeconds, total.seconds());
    if (!o.out.empty()) std::cout << fmt::format("q per arc      {}\n", o.out);
    if (o.verify) {
      std::cout << (verification.ok()
                        ? fmt::format("verification   ok ({} hexes, {} vertices, {:.3f} s)\n",
                                      verification.hexes, verification.vertices, verifySeconds)
                        : fmt::format("verification   FAILED, {} problem(s):\n",
                                      verification.count));
      for (const std::string& p : verification.problems)
        std::cout << "                 " << p << '\n';
    }
  }
  if (o.verify && !verification.ok()) {
    std::cerr << "flexhex: the quantization failed independent verification ("
              << verification.problems.front() << ")" << std::endl;
    return ExitCode::kValidation;
  }
  return ExitCode::kOk;
}

}  // namespace

void addQuantizeCommand(CLI::App& app, CommandBody& selected) {
  auto o = std::make_shared<QuantizeCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "quantize", "Quantize the T-mesh: integer arc lengths for a target hex count");
  addQuantizeOptions(cmd, *o);
  cmd->add_flag("--json", o->json, "print one JSON object");
  addQuietFlag(cmd, o->quiet);
  cmd->add_flag(
      "--verify,!--no-verify", o->verify,
      "check the implied hex connectivity independently (default; exit code 5 if it fails)");
  addOutputOption(cmd, o->out, "write q per arc (and its scaled length) to this text file", false,
                  "--out");
  cmd->callback([o, &selected] { selected = [o] { return runQuantize(*o); }; });
}

}  // namespace flexhex::cli
