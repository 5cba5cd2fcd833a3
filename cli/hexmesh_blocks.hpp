#pragma once
// `hexmesh --block-structured LAYOUT_TARGET --target N [--layout-out L.vtk]`: the
// block-structured job (pipeline/block_structured.hpp), called from cmd_hexmesh.cpp.

#include <string>

#include "cli_common.hpp"
#include "quantize_options.hpp"

namespace flexhex::cli {

struct BlockStructuredCliOptions {
  const QuantizeCliOptions* quantize = nullptr;  ///< input, fine --target N, mode, solver, …
  std::string layoutTarget;                      ///< a positive number or "coarsest"
  std::string output, layoutOut;                 ///< layoutOut may be empty
  bool improve = true;
  int maxSweeps = 200;
  bool allowInvalid = false;
  bool json = false;
  double minQuality = 1e-6;
  bool ascii = false;  ///< .vtk as ASCII text (hexmesh --ascii)
};

ExitCode runBlockStructured(const BlockStructuredCliOptions& o);

}  // namespace flexhex::cli
