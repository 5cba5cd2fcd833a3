#pragma once
// Quantization options shared by `quantize` and `hexmesh`, and the read → analyse → T-mesh
// steps both start with.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/hex/verify.hpp"
#include "flexhex/mesh/seamless_map.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/tmesh/tmesh.hpp"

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
hex::VerifyOptions toVerifyOptions(const quant::QuantizeOptions& qo);

/// The input with its analysis and T-mesh (from its walls; kUnsupported if it has none).
struct Prepared {
  mesh::SeamlessMap map;
  analysis::MapAnalysis analysis;
  tmesh::TMesh tm;
};
Prepared prepare(const std::string& input);

}  // namespace flexhex::cli
