// Quantization options shared by `quantize` and `hexmesh`.
#include "quantize_options.hpp"

#include <fmt/format.h>

#include "flexhex/core/memory.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "flexhex/quant/mode_names.hpp"
#include "option_checks.hpp"

namespace flexhex::cli {

void addQuantizeOptions(CLI::App* cmd, QuantizeCliOptions& o) {
  cmd->add_option("file", o.input, "input .hexex file (walls are traced if it has none)")
      ->required();
  auto* target = cmd->add_option("--target", o.target, "target number of hexes (V_l)")
                     ->check(positiveNumber());
  cmd->add_option("--max-hexes", o.maxHexes,
                  fmt::format("refuse targets above this many hexes (default {:g}; at most {:g})",
                              o.maxHexes, quant::kMaxHexesCeiling))
      ->check(finiteNumber(1, quant::kMaxHexesCeiling));
  cmd->add_flag("--coarsest", o.coarsest,
                "the fewest hexes the method finds: the lazy loop at targets 1, 0.01 and 1e-4, "
                "the fewest verified hexes win (ties: the larger target); --target 1 is the "
                "paper's lowest setting")
      ->excludes(target);
  cmd->add_option("--mode", o.mode, "singularities: fixed, flexible or padded")
      ->check(CLI::IsMember({"fixed", "flexible", "padded"}));
  cmd->add_option("--objective", o.objective, "arc (sum of (q-l)^2) or feature")
      ->check(CLI::IsMember({"arc", "feature"}));
  cmd->add_option("--solver", o.solver,
                  "auto (exact, then isp if no proof in 30 s; default), isp (integer-sheet pump), "
                  "exact (MILP, Cbc) or brute (toys)")
      ->check(CLI::IsMember({"auto", "isp", "exact", "brute"}));
  cmd->add_option("--time-limit", o.timeLimit, "seconds for all solver calls")
      ->check(positiveNumber());
  cmd->add_option("--index-bounds", o.indexBounds,
                  "flexible/padded: allowed singularity index range LOW HIGH in quarter turns "
                  "(default -1 2)")
      ->expected(2);
  cmd->add_flag("!--no-vertex-rule", o.vertexRule,
                "do not enforce enough hex corners per vertex (the paper's rules alone; may give "
                "degenerate hexes)");
  cmd->add_flag("!--no-geometry-rules", o.geometryRules,
                "do not enforce the geometry rules (hexes around an edge vs its dihedral angle, "
                "no 180° corner on a straight feature, enough hex edges along curved curves)");
  cmd->add_option("--relax", o.relaxTrials,
                  "after the lazy loop: try dropping up to N of its rows (newest first) and keep "
                  "a drop whose re-run converges to a lower objective (default 0: off)")
      ->check(CLI::Range(0, 10000));
  addPrepareOptions(cmd, o.retrace, o.sanitize);
}

void addPrepareOptions(CLI::App* cmd, bool& retrace, bool& sanitize) {
  cmd->add_flag("--retrace", retrace,
                "ignore the file's walls and trace the motorcycle complex anew (files without "
                "walls are always traced)");
  cmd->add_flag("!--no-sanitize", sanitize,
                "refuse a map that is not exactly seamless and aligned instead of sanitizing it "
                "(exit 4)");
}

std::string prepareText(const pipeline::PrepareReport& report) {
  std::string s;
  if (report.sanitized) {
    s += fmt::format(
        "input          sanitized: residual {:.3g} → 0, {} faces snapped, {} edges aligned "
        "({:.3f} s)\n",
        report.sanitize.residualBefore, report.sanitize.facesSnapped, report.sanitize.edgesAligned,
        report.seconds.sanitize);
  }
  if (report.traced) {
    s += fmt::format(
        "input          walls traced: {} blocks, {} → {} tets, {} toroidal cuts ({:.3f} s)\n",
        report.trace.blocks, report.inputTets, report.refinedTets, report.trace.toroidalCuts,
        report.seconds.trace);
  }
  return s;
}

pipeline::PrepareOptions toPrepareOptions(const QuantizeCliOptions& o) {
  pipeline::PrepareOptions po;
  po.retrace = o.retrace;
  po.sanitize = o.sanitize;
  return po;
}

quant::QuantizeOptions toQuantizeOptions(const QuantizeCliOptions& o, double bytesPerHex,
                                         const char* job) {
  quant::QuantizeOptions qo;
  qo.targetHexes = o.coarsest || o.target <= 0 ? 1.0 : o.target;
  // The option checks (CLI::IsMember) accept only names the library knows.
  qo.mode = quant::parseSingularityMode(o.mode).value_or(quant::SingularityMode::kFixed);
  qo.objective = quant::parseObjectiveKind(o.objective).value_or(quant::ObjectiveKind::kArc);
  qo.solver = o.solver;
  qo.timeLimitSeconds = o.timeLimit;
  qo.indexLow = o.indexBounds[0];
  qo.indexHigh = o.indexBounds[1];
  qo.vertexRule = o.vertexRule;
  qo.geometryRules = o.geometryRules;
  qo.relaxTrials = o.relaxTrials;
  qo.maxHexes = o.maxHexes;
  // The command's own estimate first (hexmesh needs more than quantize), then the library's.
  quant::checkTarget(qo.targetHexes, qo.maxHexes, bytesPerHex, core::availableMemoryBytes(), job);
  quant::checkQuantizeOptions(qo);
  qo.coarsest = o.coarsest;
  // Only layouts the independent verifier accepts count as coarsest (the same check that
  // `quantize --verify` and `hexmesh` run on the result).
  if (o.coarsest) pipeline::acceptVerifiedOnly(qo);
  return qo;
}

}  // namespace flexhex::cli
