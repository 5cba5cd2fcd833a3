// flexhex quantize FILE [--target N | --coarsest] [--mode fixed] [--objective arc]
//                       [--solver isp|exact] [--time-limit S] [--json] [--out Q.txt]
#include <fmt/format.h>

#include <fstream>
#include <iostream>

#include "cli_common.hpp"
#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/hex/verify.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"

namespace flexhex::cli {
namespace {

struct QuantizeCliOptions {
  std::string input;
  double target = 0;
  bool coarsest = false;
  std::string mode = "fixed";
  std::string objective = "arc";
  std::string solver = "auto";
  double timeLimit = 600;
  bool json = false;
  bool verify = true;
  std::vector<int> indexBounds{-1, 2};
  bool vertexRule = true;
  std::string out;
};

quant::SingularityMode parseMode(const std::string& m) {
  if (m == "fixed") return quant::SingularityMode::kFixed;
  if (m == "flexible") return quant::SingularityMode::kFlexible;
  return quant::SingularityMode::kPadded;
}

ExitCode runQuantize(const QuantizeCliOptions& o) {
  core::Stopwatch total, watch;
  const mesh::SeamlessMap map = io::readHexex(o.input);
  const analysis::MapAnalysis analysis = analysis::analyzeMap(map);
  if (!map.hasWallSection) {
    throw core::Error(core::ErrorCode::kUnsupported,
                      "the file has no wall facets; tracing the motorcycle complex from scratch is "
                      "not implemented yet",
                      {o.input, 0});
  }
  const tmesh::TMesh tm = tmesh::buildFromWalls(map, analysis);
  const double prepareSeconds = watch.seconds();

  quant::QuantizeOptions qo;
  qo.targetHexes = o.coarsest || o.target <= 0 ? 1.0 : o.target;
  qo.mode = parseMode(o.mode);
  qo.objective =
      o.objective == "feature" ? quant::ObjectiveKind::kFeature : quant::ObjectiveKind::kArc;
  qo.solver = o.solver;
  qo.timeLimitSeconds = o.timeLimit;
  qo.indexLow = o.indexBounds[0];
  qo.indexHigh = o.indexBounds[1];
  qo.vertexRule = o.vertexRule;
  const quant::QuantizationResult r = quant::quantize(map, tm, qo);
  hex::HexVerification verification;
  double verifySeconds = 0;
  if (o.verify) {
    core::Stopwatch vw;
    hex::VerifyOptions vo;
    vo.mode = qo.mode;
    vo.indexLow = qo.indexLow;
    vo.indexHigh = qo.indexHigh;
    verification = hex::verifyQuantization(map, tm, r.q, vo);
    verifySeconds = vw.seconds();
  }

  if (!o.out.empty()) {
    std::ofstream out(o.out);
    if (!out) throw core::Error(core::ErrorCode::kIo, "cannot write file", {o.out, 0});
    out << "# arc q length_scaled\n";
    for (std::size_t a = 0; a < r.q.size(); ++a)
      out << a << ' ' << r.q[a] << ' '
          << fmt::format("{:.6g}", tm.arcs[core::ArcId::fromIndex(a)].length.get_d() * r.scale)
          << '\n';
    if (!out) throw core::Error(core::ErrorCode::kIo, "write failed", {o.out, 0});
  }

  Json byKind = Json::object();
  for (const auto& [kind, n] : r.constraintsByKind) byKind[std::string(quant::toString(kind))] = n;
  if (o.json) {
    Json j;
    j["file"] = o.input;
    j["mode"] = o.mode;
    j["index_bounds"] = o.indexBounds;
    j["vertex_rule"] = o.vertexRule;
    j["objective_kind"] = o.objective;
    j["solver"] = r.solver;
    j["solver_status"] = r.solverStatus;
    j["target"] = r.target;
    j["scale"] = r.scale;
    j["hexes"] = r.hexes;
    j["objective"] = r.objective;
    j["d_feature"] = r.featureDistortion;
    j["d_arc"] = r.arcDistortion;
    j["feature_paths"] = r.featurePaths;
    j["lower_bound"] = std::isfinite(r.lowerBound) ? Json(r.lowerBound) : Json(nullptr);
    j["lazy_iterations"] = r.lazyIterations;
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
      j["seconds_detail"]["verify"] = verifySeconds;
    } else {
      j["verified"] = nullptr;
    }
    j["peak_memory_bytes"] = core::peakMemoryBytes();
    printJson(j);
  } else {
    std::cout << fmt::format("quantization   {} hexes for target {} (scale {:.4g})\n", r.hexes,
                             r.target, r.scale);
    std::cout << fmt::format("objective      {:.6g} ({} objective, solver {} → {})\n", r.objective,
                             o.objective, r.solver, r.solverStatus);
    std::cout << fmt::format(
        "distortion     d_feature {:.6g} over {} feature paths, d_arc {:.6g} ({} singularities)\n",
        r.featureDistortion, r.featurePaths, r.arcDistortion, o.mode);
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
  auto o = std::make_shared<QuantizeCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "quantize", "Quantize the T-mesh: integer arc lengths for a target hex count");
  cmd->add_option("file", o->input, "input .hexex file with wall facets")->required();
  auto* target = cmd->add_option("--target", o->target, "target number of hexes (V_l)")
                     ->check(CLI::PositiveNumber);
  cmd->add_flag("--coarsest", o->coarsest,
                "target 1 hex: the coarsest layout (the paper's lowest setting)")
      ->excludes(target);
  cmd->add_option("--mode", o->mode, "singularities: fixed, flexible or padded")
      ->check(CLI::IsMember({"fixed", "flexible", "padded"}));
  cmd->add_option("--objective", o->objective, "arc (sum of (q-l)^2) or feature")
      ->check(CLI::IsMember({"arc", "feature"}));
  cmd->add_option("--solver", o->solver,
                  "auto (exact, then isp if no proof in 30 s; default), isp (integer-sheet pump), "
                  "exact (MILP, Cbc) or brute (toys)")
      ->check(CLI::IsMember({"auto", "isp", "exact", "brute"}));
  cmd->add_option("--time-limit", o->timeLimit, "seconds for all solver calls")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--index-bounds", o->indexBounds,
                  "flexible/padded: allowed singularity index range LOW HIGH in quarter turns "
                  "(default -1 2)")
      ->expected(2);
  cmd->add_flag("!--no-vertex-rule", o->vertexRule,
                "do not enforce enough hex corners per vertex (the paper's rules alone; may give "
                "degenerate hexes)");
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_flag(
      "--verify,!--no-verify", o->verify,
      "check the implied hex connectivity independently (default; exit code 5 if it fails)");
  cmd->add_option("--out", o->out, "write q per arc to this file");
  cmd->callback([o, &selected] { selected = [o] { return runQuantize(*o); }; });
}

}  // namespace flexhex::cli
