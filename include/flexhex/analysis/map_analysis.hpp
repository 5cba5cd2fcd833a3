#pragma once
/// The analysis stage (DESIGN §3.2): transitions, singularities and features of a map, with
/// the alignment checks every later stage relies on.

#include <optional>
#include <string>
#include <vector>

#include "flexhex/analysis/features.hpp"

namespace flexhex::analysis {

struct AnalysisOptions {
  TransitionOptions transitions;
  /// Throw kNotAligned if a singular or feature element is not parametric-axis aligned.
  bool requireAligned = true;
};

/// Wall-clock seconds per analysis step.
struct AnalysisTimings {
  double transitions = 0, singularities = 0, features = 0;
};

struct MapAnalysis {
  AnalysisTimings seconds;
  FaceTransitions transitions;
  Singularities singularities;
  Features features;
};

/// Runs the whole analysis. Throws core::Error(kNotSeamless / kNotAligned / kInvalidInput).
MapAnalysis analyzeMap(const mesh::SeamlessMap& map, const AnalysisOptions& options = {});

/// Human-readable list of alignment problems (empty if none).
std::vector<std::string> alignmentProblems(const mesh::SeamlessMap& map,
                                           const MapAnalysis& analysis, std::size_t maxListed = 10);

}  // namespace flexhex::analysis
