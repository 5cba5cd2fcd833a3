#include "flexhex/analysis/map_summary.hpp"

#include "flexhex/mesh/components.hpp"
#include "flexhex/mesh/param_volume.hpp"

namespace flexhex::analysis {

MapSummary summarize(const mesh::SeamlessMap& map, const MapAnalysis& a) {
  const mesh::TetMesh& mesh = map.mesh;
  MapSummary s;
  s.vertices = mesh.numVertices();
  s.tets = mesh.numTets();
  s.faces = mesh.numFaces();
  s.edges = mesh.numEdges();
  for (FaceId f : mesh.faces()) s.boundaryFaces += mesh.isBoundary(f);
  s.meshComponents = mesh::tetComponents(mesh, {}).count;
  s.boundaryEuler = mesh::boundaryComponents(mesh).eulerCharacteristic;
  {
    mesh::Volume6Sum volume6;  // exact, on machine words where the packed values allow
    for (core::TetId t : mesh.tets()) volume6.add(map.params, t);
    s.paramVolume = volume6.value() / 6;
  }

  s.wallFacets = map.walls.size();
  core::IdVector<FaceId, std::uint8_t> isWall(mesh.numFaces(), 0);
  for (FaceId f : map.walls) isWall[f] = 1;
  s.blocksFromWalls = mesh::tetComponents(mesh, isWall).count;

  s.nonIdentityTransitions = a.transitions.numNonIdentity();
  s.maxSeamResidual = a.transitions.maxResidual();
  for (EdgeId e : a.singularities.edges) {
    auto& bucket = mesh.isBoundary(e) ? s.singularBoundary : s.singularInterior;
    ++bucket[a.singularities.index[e]];
  }
  s.singularCurves = a.singularities.curves.size();
  s.singularNodes = a.singularities.nodes.size();
  s.featureVertices = a.features.vertices.size();
  s.featureEdges = a.features.edges.size();
  s.featureFaces = a.features.faces.size();
  s.explicitFeatureVertices = map.features.vertices.size();
  s.explicitFeatureEdges = map.features.edges.size();
  s.explicitFeatureFaces = map.features.faces.size();
  s.featureCurveBreaks = a.features.curveBreaks.size();
  s.featureCurves = a.features.curves.size();
  s.featureSurfaces = a.features.surfaces.size();
  s.unalignedSingularEdges = a.singularities.unaligned.size();
  s.unalignedFeatureEdges = a.features.unalignedEdges.size();
  s.unalignedFeatureFaces = a.features.unalignedFaces.size();
  return s;
}

}  // namespace flexhex::analysis
