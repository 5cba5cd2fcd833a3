#pragma once
/// Features of a seamless map (DESIGN §3.2, paper §3.1): explicit markers, the boundary as a
/// feature surface, sharp boundary singular edges as feature curves, and implied features,
/// grouped into feature curves and feature surfaces.
///
/// Definitions (shared with the independent checker tests/tools/hexex_reference.py):
/// - feature faces: explicit ∪ boundary faces;
/// - feature edges: explicit ∪ boundary edges of non-zero index ∪ edges with a number of
///   feature faces other than 0 and 2 ∪ creases (exactly two feature faces whose parametric
///   normals lie along different axes);
/// - feature vertices: explicit ∪ vertices with a number of feature edges other than 0 and 2;
/// - feature curves: maximal chains of feature edges, broken at feature vertices, at vertices
///   where the chain changes parametric axis and at vertices touching a non-feature singular
///   edge;
/// - feature surfaces: components of feature faces connected across edges that are neither
///   feature nor singular edges.

#include <cstdint>
#include <vector>

#include "flexhex/analysis/singularities.hpp"

namespace flexhex::analysis {

using core::FeatureCurveId;
using core::FeatureSurfaceId;

/// Why an element is a feature (bit flags; 0 = not a feature).
enum FeatureFlag : std::uint8_t {
  kFeatureExplicit = 1,  ///< marked in the input
  kFeatureBoundary = 2,  ///< boundary face
  kFeatureSharp = 4,     ///< boundary edge with non-zero index
  kFeatureImplied = 8,   ///< edge/vertex where ≠ 0, ≠ 2 higher-dimensional features meet
  kFeatureCrease = 16,   ///< edge between two feature faces of different normal axes
};

struct FeatureCurve {
  std::vector<EdgeId> edges;
  /// edges.size() + 1 vertices in chain order; front() == back() for a closed curve.
  std::vector<VertexId> vertices;
  bool closed = false;
};

struct FeatureSurface {
  std::vector<FaceId> faces;
};

struct Features {
  core::IdVector<FaceId, std::uint8_t> faceFlags;
  core::IdVector<EdgeId, std::uint8_t> edgeFlags;
  core::IdVector<VertexId, std::uint8_t> vertexFlags;
  /// Complete sets, ascending.
  std::vector<FaceId> faces;
  std::vector<EdgeId> edges;
  std::vector<VertexId> vertices;
  /// Vertices where feature curves end: feature vertices plus axis-change and singular break
  /// points (ascending).
  std::vector<VertexId> curveBreaks;
  core::IdVector<VertexId, std::uint8_t> isCurveBreak;
  /// Break points that end two feature curves of one axis only because a non-feature
  /// singular edge touches them there (no feature vertex, no axis change). Singularities may
  /// move in flexible modes, so there the two curves are one critical curve
  /// (quant/critical_entities.hpp).
  core::IdVector<VertexId, std::uint8_t> isSingularBreak;

  core::IdVector<FeatureCurveId, FeatureCurve> curves;
  core::IdVector<EdgeId, FeatureCurveId> curveOfEdge;
  core::IdVector<FeatureSurfaceId, FeatureSurface> surfaces;
  core::IdVector<FaceId, FeatureSurfaceId> surfaceOfFace;

  /// Alignment problems: feature edges not along a parametric axis, feature faces not in a
  /// parametric axis plane.
  std::vector<EdgeId> unalignedEdges;
  std::vector<FaceId> unalignedFaces;

  [[nodiscard]] bool isFeature(FaceId f) const { return faceFlags[f] != 0; }
  [[nodiscard]] bool isFeature(EdgeId e) const { return edgeFlags[e] != 0; }
  [[nodiscard]] bool isFeature(VertexId v) const { return vertexFlags[v] != 0; }
};

Features computeFeatures(const mesh::SeamlessMap& map, const FaceTransitions& transitions,
                         const Singularities& singularities);

/// The parametric axis normal to face f in the chart of tet t, if f is axis-planar there.
std::optional<core::Axis> faceNormalAxis(const mesh::SeamlessMap& map, FaceId f, core::TetId t);

}  // namespace flexhex::analysis
