#pragma once
// Quantization options shared by `quantize` and `hexmesh`.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/quant/quantize_limits.hpp"

namespace flexhex::cli {

/// Defaults come from the library structs (quant::QuantizeOptions, pipeline::PrepareOptions):
/// the options bind to their fields, so there is no second copy of a default here.
struct QuantizeCliOptions {
  std::string input;
  double target = 0;  ///< 0: not given (--coarsest, or the library's default target)
  quant::QuantizeOptions quantize;
  /// Names as the library spells them (quant::toString), checked against its lists.
  std::string mode = std::string(quant::toString(quantize.mode));
  std::string objective = std::string(quant::toString(quantize.objective));
  std::string solver = std::string(quant::toString(quantize.solver));
  std::vector<int> indexBounds{quantize.indexLow, quantize.indexHigh};
  pipeline::PrepareOptions prepare;
  double tolerance = -1;  ///< --tolerance (negative: not given)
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

/// Registers --retrace, --no-sanitize and --tolerance (part of addQuantizeOptions; tmesh uses
/// it alone). `tolerance` is applied by toPrepareOptions / applyTolerance.
void addPrepareOptions(CLI::App* cmd, pipeline::PrepareOptions& prepare, double& tolerance);
/// --no-sanitize and --tolerance alone (trace: its walls are always traced).
void addSanitizeOptions(CLI::App* cmd, pipeline::PrepareOptions& prepare, double& tolerance);

/// A --tolerance given (>= 0) becomes the sanitizer's residual tolerance.
void applyTolerance(double tolerance, sanitize::SanitizeOptions& options);

}  // namespace flexhex::cli
