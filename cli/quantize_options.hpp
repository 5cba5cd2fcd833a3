#pragma once
// Quantization options shared by `quantize` and `hexmesh`.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/quant/quantize_limits.hpp"

namespace flexhex::cli {

struct QuantizeCliOptions {
  std::string input;
  double target = 0;
  double maxHexes = quant::QuantizeOptions{}.maxHexes;
  bool coarsest = false;
  std::string mode = "fixed";
  std::string objective = "arc";
  std::string solver = "auto";
  double timeLimit = 600;
  std::vector<int> indexBounds{-1, 2};
  bool vertexRule = true;
  bool geometryRules = true;
  int relaxTrials = 0;
  bool retrace = false;
  bool sanitize = true;
};

/// Registers FILE, --target/--coarsest, --max-hexes, --mode, --objective, --solver,
/// --time-limit, --index-bounds, --no-vertex-rule, --no-geometry-rules, --relax, --retrace and
/// --no-sanitize on `cmd`.
void addQuantizeOptions(CLI::App* cmd, QuantizeCliOptions& o);

/// The library options, checked (quant::checkQuantizeOptions: target within --max-hexes and
/// the memory it needs, time limit, index bounds). Call it before reading the input, so that
/// an absurd target is refused before any allocation. Throws core::Error(kInvalidArgument).
/// `bytesPerHex` and `job` are those of the command's whole job (quantize_limits.hpp), for the
/// memory estimate and the message.
quant::QuantizeOptions toQuantizeOptions(const QuantizeCliOptions& o,
                                         double bytesPerHex = quant::kQuantizeBytesPerHex,
                                         const char* job = "quantizing");

/// One text line per thing preparing did ("input  sanitized …", "input  walls traced …"), or
/// nothing if the input was used as given.
std::string prepareText(const pipeline::PrepareReport& report);

/// How the input is prepared (tracing).
pipeline::PrepareOptions toPrepareOptions(const QuantizeCliOptions& o);

/// Registers --retrace and --no-sanitize (part of addQuantizeOptions; tmesh uses it alone).
void addPrepareOptions(CLI::App* cmd, bool& retrace, bool& sanitize);

}  // namespace flexhex::cli
