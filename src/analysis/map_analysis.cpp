#include "flexhex/analysis/map_analysis.hpp"

#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/core/stopwatch.hpp"

namespace flexhex::analysis {
namespace {

using mesh::edgeName;
using mesh::faceName;

}  // namespace

std::vector<std::string> alignmentProblems(const mesh::SeamlessMap& map, const MapAnalysis& a,
                                           std::size_t maxListed) {
  std::vector<std::string> out;
  auto add = [&](std::string s) {
    if (out.size() < maxListed) out.push_back(std::move(s));
  };
  for (EdgeId e : a.singularities.unaligned)
    add("singular " + edgeName(map.mesh, e) + " is not along a parametric axis");
  for (EdgeId e : a.singularities.holonomyMismatch)
    add(edgeName(map.mesh, e) + ": transition holonomy disagrees with its parametric angle");
  for (EdgeId e : a.features.unalignedEdges)
    add("feature " + edgeName(map.mesh, e) + " is not along a parametric axis");
  for (FaceId f : a.features.unalignedFaces)
    add("feature " + faceName(map.mesh, f) + " is not in a parametric axis plane");
  const std::size_t total = a.singularities.unaligned.size() +
                            a.singularities.holonomyMismatch.size() +
                            a.features.unalignedEdges.size() + a.features.unalignedFaces.size();
  if (total > out.size()) out.push_back("... " + std::to_string(total - out.size()) + " more");
  return out;
}

MapAnalysis analyzeMap(const mesh::SeamlessMap& map, const AnalysisOptions& options) {
  MapAnalysis a;
  core::Stopwatch watch;
  a.transitions = computeTransitions(map, options.transitions);
  a.seconds.transitions = watch.seconds();
  watch.restart();
  a.singularities = computeSingularities(map, a.transitions);
  a.seconds.singularities = watch.seconds();
  watch.restart();
  a.features = computeFeatures(map, a.transitions, a.singularities);
  a.seconds.features = watch.seconds();
  if (options.requireAligned) {
    const std::vector<std::string> problems = alignmentProblems(map, a);
    if (!problems.empty()) {
      std::string msg = "the map is not aligned to its singularities and features:";
      for (const std::string& p : problems) msg += "\n  " + p;
      throw core::Error(core::ErrorCode::kNotAligned, msg, {map.source, 0});
    }
  }
  return a;
}

}  // namespace flexhex::analysis
