#pragma once
/// What `flexhex info` reports about a map, as one call: read, analyse (alignment problems
/// are reported, not thrown), summarize. The CLI prints it as text or JSON; the Python
/// bindings return infoReport as a dict.

#include <filesystem>
#include <string>
#include <vector>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/analysis/map_summary.hpp"
#include "flexhex/core/progress.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/mesh/seamless_map.hpp"
#include "flexhex/pipeline/report.hpp"

namespace flexhex::pipeline {

struct MapInfoOptions {
  /// Accept face transitions with a residual up to this value (decimal inputs); negative: the
  /// analysis default (analysis::TransitionOptions).
  double tolerance = -1;
  /// Stages "read" and "analysis" as they start and end (core/progress.hpp).
  core::ProgressSink progress;
};

struct MapInfo {
  mesh::SeamlessMap map;
  io::HexexReadReport read;  ///< the reader's warnings
  analysis::MapAnalysis analysis;
  analysis::MapSummary summary;
  /// analysis::alignmentProblems: empty if aligned; later stages refuse a map with problems.
  std::vector<std::string> alignment;
  struct Seconds {
    double read = 0, summary = 0;
  } seconds;
};

/// A singularity index (quarter turns) as the reports key it: "+1", "-1", "0".
[[nodiscard]] std::string indexKey(int index);

/// Reads `input` and analyses it without requiring alignment. Throws core::Error: the
/// reader's errors, kNotSeamless if a transition is not in Oct × translation.
MapInfo describeMap(const std::filesystem::path& input, const MapInfoOptions& options = {});

/// The report of `flexhex info --json`: counts, parametric volume, walls, transitions,
/// singular edges by index, curves, nodes, features, alignment, warnings, times (seconds.total
/// = `totalSeconds`, the caller's whole run) and peak memory. `file` is the input as named.
[[nodiscard]] Json infoReport(const MapInfo& info, const std::string& file, double totalSeconds);

}  // namespace flexhex::pipeline
