// Quantization options shared by `quantize` and `hexmesh`.
#include "quantize_options.hpp"

#include <fmt/format.h>

#include "flexhex/core/memory.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "option_checks.hpp"

namespace flexhex::cli {

void addQuantizeOptions(CLI::App* cmd, QuantizeCliOptions& o) {
  cmd->add_option("file", o.input, "input .hexex file (walls are traced if it has none)")
      ->required();
  auto* target = cmd->add_option("--target", o.target, "target number of hexes (V_l)")
                     ->check(positiveNumber());
  target->default_str("");
  cmd->add_option("--max-hexes", o.quantize.maxHexes,
                  fmt::format("refuse targets above this many hexes (at most {:g})",
                              quant::kMaxHexesCeiling))
      ->check(finiteNumber(1, quant::kMaxHexesCeiling));
  cmd->add_flag("--coarsest", o.quantize.coarsest,
                "the fewest hexes the method finds: the lazy loop at targets 1, 0.01 and 1e-4, "
                "the fewest verified hexes win (ties: the larger target); --target 1 is the "
                "paper's lowest setting")
      ->excludes(target);
  cmd->add_option("--mode", o.mode, "singularities: fixed, flexible or padded")
      ->check(CLI::IsMember(quant::singularityModeNames()));
  cmd->add_option("--objective", o.objective, "arc (sum of (q-l)^2) or feature")
      ->check(CLI::IsMember(quant::objectiveNames()));
  cmd->add_option(
         "--solver", o.solver,
         fmt::format("auto (exact, then isp if no proof in {:g} s), isp (integer-sheet pump), "
                     "exact (MILP, Cbc) or brute (toys)",
                     o.quantize.autoExactSeconds))
      ->check(CLI::IsMember(quant::solverNames()));
  cmd->add_option("--time-limit", o.quantize.timeLimitSeconds, "seconds for all solver calls")
      ->check(positiveNumber());
  cmd->add_option("--index-bounds", o.indexBounds,
                  "flexible/padded: allowed singularity index range LOW HIGH in quarter turns")
      ->expected(2)
      ->check(finiteNumber(-1000, 1000));
  cmd->add_flag("!--no-vertex-rule", o.quantize.vertexRule,
                "do not enforce enough hex corners per vertex (the paper's rules alone; may give "
                "degenerate hexes)");
  cmd->add_flag("!--no-geometry-rules", o.quantize.geometryRules,
                "do not enforce the geometry rules (hexes around an edge vs its dihedral angle, "
                "no 180° corner on a straight feature, enough hex edges along curved curves)");
  cmd->add_flag("--refinable-rules", o.quantize.refinableLayout,
                "vertex and geometry rules as for a layout that is refined: curved boundary "
                "needs two hexes around an edge and two corners at a vertex, like a flat face");
  cmd->add_option("--relax", o.quantize.relaxTrials,
                  "after the lazy loop: try dropping up to N of its rows (newest first) and keep "
                  "a drop whose re-run converges to a lower objective (0: off)")
      ->check(finiteNumber(0, quant::kMaxRetrials));
  cmd->add_flag("!--no-arc-candidate", o.quantize.arcCandidate,
                "feature objective: do not also run the arc objective's loop and take its "
                "layout when it scores lower on the feature objective");
  cmd->add_option("--cluster-branches", o.quantize.clusterBranches,
                  "flexible/padded, after the lazy loop: up to N branches that keep a cluster "
                  "it split merged and lay a further singularity onto it instead, keeping a "
                  "better result (-1: 8 with --coarsest, else 0; 0: off)")
      ->check(finiteNumber(-1, quant::kMaxRetrials));
  cmd->add_option("--coarsest-restarts", o.quantize.coarsestRestarts,
                  "with --coarsest: after the sweep, N arc-objective loops at target 1 with "
                  "jittered arc targets, each taken only if it has fewer verified hexes (-1: " +
                      std::to_string(quant::kCoarsestRestarts) +
                      " in flexible mode, 0 in fixed and padded mode; 0: off)")
      ->check(finiteNumber(-1, quant::kMaxRetrials));
  addPrepareOptions(cmd, o.prepare, o.tolerance);
}

void addPrepareOptions(CLI::App* cmd, pipeline::PrepareOptions& prepare, double& tolerance) {
  cmd->add_flag("--retrace", prepare.retrace,
                "ignore the file's walls and trace the motorcycle complex anew (files without "
                "walls are always traced)");
  addSanitizeOptions(cmd, prepare, tolerance);
}

void addSanitizeOptions(CLI::App* cmd, pipeline::PrepareOptions& prepare, double& tolerance) {
  cmd->add_flag("!--no-sanitize", prepare.sanitize,
                "refuse a map that is not exactly seamless and aligned instead of sanitizing it "
                "(exit 4)");
  const sanitize::SanitizeOptions defaults;
  addToleranceOption(cmd, tolerance,
                     fmt::format("such faces are snapped when the map is sanitized, whatever "
                                 "their size (otherwise: up to {:g} of the face size or {:g} of "
                                 "the parameter scale)",
                                 defaults.maxRelativeResidual, defaults.absoluteTolerance));
}

void applyTolerance(double tolerance, sanitize::SanitizeOptions& options) {
  if (tolerance >= 0) options.residualTolerance = tolerance;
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
  pipeline::PrepareOptions po = o.prepare;
  applyTolerance(o.tolerance, po.sanitizeOptions);
  return po;
}

quant::QuantizeOptions toQuantizeOptions(const QuantizeCliOptions& o, double bytesPerHex,
                                         const char* job) {
  quant::QuantizeOptions qo = o.quantize;
  if (!qo.coarsest && o.target > 0) qo.targetHexes = o.target;
  // The names were checked against the same lists when parsed (CLI::IsMember).
  qo.mode = quant::parseSingularityMode(o.mode).value();
  qo.objective = quant::parseObjective(o.objective).value();
  qo.solver = quant::parseSolver(o.solver).value();
  qo.indexLow = o.indexBounds[0];
  qo.indexHigh = o.indexBounds[1];
  // The command's own estimate first (hexmesh needs more than quantize), then the library's.
  quant::checkTarget(qo.targetHexes, qo.maxHexes, bytesPerHex, core::availableMemoryBytes(), job);
  quant::checkQuantizeOptions(qo);
  if (qo.coarsest) {
    // Only layouts the independent verifier accepts count as coarsest (the same check that
    // `quantize --verify` and `hexmesh` run on the result).
    const hex::VerifyOptions vo = pipeline::verifyOptionsFor(qo);
    qo.accept = [vo](const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                     const quant::Quantization& q) {
      return hex::verifyQuantization(map, tm, q, vo).count == 0;
    };
  }
  return qo;
}

}  // namespace flexhex::cli
