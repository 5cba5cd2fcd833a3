// `flexhex info` as a library call and its JSON report.
#include "flexhex/pipeline/map_info.hpp"

#include <map>

#include "flexhex/core/stopwatch.hpp"

namespace flexhex::pipeline {
namespace {

Json indexCounts(const std::map<int, std::size_t>& counts) {
  Json j = Json::object();
  for (const auto& [index, n] : counts) j[indexKey(index)] = n;
  return j;
}

}  // namespace

std::string indexKey(int index) {
  return index > 0 ? "+" + std::to_string(index) : std::to_string(index);
}

MapInfo describeMap(const std::filesystem::path& input, const MapInfoOptions& options) {
  MapInfo info;
  core::Stopwatch watch;
  {
    const core::ProgressStage stage(options.progress, "read");
    info.map = io::readHexex(input, {}, &info.read);
  }
  info.seconds.read = watch.seconds();
  analysis::AnalysisOptions ao;
  ao.requireAligned = false;  // info reports alignment problems instead of failing on them
  if (options.tolerance >= 0) ao.transitions.tolerance = options.tolerance;
  {
    const core::ProgressStage stage(options.progress, "analysis");
    info.analysis = analysis::analyzeMap(info.map, ao);
  }
  watch.restart();
  info.summary = analysis::summarize(info.map, info.analysis);
  info.seconds.summary = watch.seconds();
  info.alignment = analysis::alignmentProblems(info.map, info.analysis);
  return info;
}

Json infoReport(const MapInfo& info, const std::string& file, double totalSeconds) {
  const analysis::MapSummary& s = info.summary;
  const analysis::MapAnalysis& analysis = info.analysis;
  Json j;
  j["file"] = file;
  j["exact_syntax"] = info.map.exactSyntax;
  j["vertices"] = s.vertices;
  j["tets"] = s.tets;
  j["faces"] = s.faces;
  j["edges"] = s.edges;
  j["boundary_faces"] = s.boundaryFaces;
  j["mesh_components"] = s.meshComponents;
  j["boundary_euler_characteristics"] = s.boundaryEuler;
  j["param_volume"] = s.paramVolume.get_d();
  j["param_volume_exact"] = s.paramVolume.get_str();
  j["wall_facets"] = s.wallFacets;
  j["blocks_from_walls"] = s.blocksFromWalls;
  j["nonidentity_transitions"] = s.nonIdentityTransitions;
  j["exactly_seamless"] = analysis.transitions.isExact();
  j["max_residual"] = s.maxSeamResidual;
  j["singular_edges"] = {{"interior", indexCounts(s.singularInterior)},
                         {"boundary", indexCounts(s.singularBoundary)}};
  j["singular_curves"] = s.singularCurves;
  j["singular_nodes"] = s.singularNodes;
  j["feature_vertices"] = s.featureVertices;
  j["feature_edges"] = s.featureEdges;
  j["feature_faces"] = s.featureFaces;
  j["explicit_feature_vertices"] = s.explicitFeatureVertices;
  j["explicit_feature_edges"] = s.explicitFeatureEdges;
  j["explicit_feature_faces"] = s.explicitFeatureFaces;
  j["feature_curve_breaks"] = s.featureCurveBreaks;
  j["feature_curves"] = s.featureCurves;
  j["feature_surfaces"] = s.featureSurfaces;
  j["unaligned_singular_edges"] = s.unalignedSingularEdges;
  j["unaligned_feature_edges"] = s.unalignedFeatureEdges;
  j["unaligned_feature_faces"] = s.unalignedFeatureFaces;
  j["aligned"] = info.alignment.empty();
  j["warnings"] = info.read.warnings;
  j["seconds"] = {{"read", info.seconds.read},
                  {"transitions", analysis.seconds.transitions},
                  {"singularities", analysis.seconds.singularities},
                  {"features", analysis.seconds.features},
                  {"summary", info.seconds.summary},
                  {"total", totalSeconds}};
  j["peak_memory_bytes"] = core::peakMemoryBytes();
  return j;
}

}  // namespace flexhex::pipeline
