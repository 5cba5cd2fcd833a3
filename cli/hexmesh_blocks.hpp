#pragma once
// `hexmesh --block-structured LAYOUT_TARGET --target N [--layout-output L.vtk]`: the
// block-structured job (pipeline/block_structured.hpp), called from cmd_hexmesh.cpp.

#include <string>

#include "cli_common.hpp"
#include "flexhex/hex/quality.hpp"
#include "flexhex/hex/untangle.hpp"
#include "quantize_options.hpp"

namespace flexhex::cli {

struct BlockStructuredCliOptions {
  const QuantizeCliOptions* quantize = nullptr;  ///< input, fine --target N, mode, solver, …
  std::string layoutTarget;                      ///< a positive number or "coarsest"
  std::string output, layoutOut;                 ///< layoutOut may be empty
  /// hexmesh's improvement and validity options (--no-improve, --untangler, --max-sweeps,
  /// --max-iterations, --min-quality), used for the layout and the fine mesh.
  const pipeline::HexMeshOptions* job = nullptr;
  bool allowInvalid = false;
  bool json = false;
  bool ascii = false;           ///< .vtk as ASCII text (hexmesh --ascii)
  int layoutRetries = 0;        ///< --layout-retries (BlockStructuredOptions::layoutRetries)
  bool refinableLayout = true;  ///< --layout-rules refinable|chord
  int layoutCuts = 0;           ///< --layout-cuts (BlockStructuredOptions::layoutCuts)
  bool stricterModes = true;    ///< not --no-stricter-modes (BlockStructuredOptions)
};

ExitCode runBlockStructured(const BlockStructuredCliOptions& o);

/// The `improved`, `unrepairable` and `improve note` lines of hexmesh's text output (plain and
/// block-structured): the quality after improvement, the untangler's work, and every note —
/// a capped phase among them — so that no cap goes unreported.
void printImprovement(const hex::ImproveReport& improve, const hex::HexQuality& quality);

}  // namespace flexhex::cli
