#pragma once
/// The figures `flexhex info` reports about an input map (all computed, none estimated).

#include <map>
#include <string>
#include <vector>

#include "flexhex/analysis/map_analysis.hpp"

namespace flexhex::analysis {

struct MapSummary {
  std::size_t vertices = 0, tets = 0, faces = 0, edges = 0, boundaryFaces = 0;
  std::size_t meshComponents = 0;
  /// Euler characteristic of each boundary component.
  std::vector<long> boundaryEuler;
  core::Rational paramVolume;  ///< exact sum of tet parametric volumes
  std::size_t wallFacets = 0;
  std::size_t blocksFromWalls = 0;  ///< tet components separated by walls (and the boundary)
  std::size_t nonIdentityTransitions = 0;
  double maxSeamResidual = 0;
  /// Singular edge counts by index (quarter turns), interior and boundary.
  std::map<int, std::size_t> singularInterior, singularBoundary;
  std::size_t singularCurves = 0, singularNodes = 0;
  std::size_t featureVertices = 0, featureEdges = 0, featureFaces = 0;
  std::size_t explicitFeatureVertices = 0, explicitFeatureEdges = 0, explicitFeatureFaces = 0;
  std::size_t featureCurveBreaks = 0;
  std::size_t featureCurves = 0, featureSurfaces = 0;
  std::size_t unalignedSingularEdges = 0, unalignedFeatureEdges = 0, unalignedFeatureFaces = 0;
};

MapSummary summarize(const mesh::SeamlessMap& map, const MapAnalysis& analysis);

}  // namespace flexhex::analysis
