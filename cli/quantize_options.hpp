#pragma once
// Quantization options shared by `quantize` and `hexmesh`.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "flexhex/quant/quantize.hpp"

namespace flexhex::cli {

struct QuantizeCliOptions {
  std::string input;
  double target = 0;
  bool coarsest = false;
  std::string mode = "fixed";
  std::string objective = "arc";
  std::string solver = "auto";
  double timeLimit = 600;
  std::vector<int> indexBounds{-1, 2};
  bool vertexRule = true;
};

/// Registers FILE, --target/--coarsest, --mode, --objective, --solver, --time-limit,
/// --index-bounds and --no-vertex-rule on `cmd`.
void addQuantizeOptions(CLI::App* cmd, QuantizeCliOptions& o);

quant::QuantizeOptions toQuantizeOptions(const QuantizeCliOptions& o);

}  // namespace flexhex::cli
