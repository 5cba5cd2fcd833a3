#pragma once
// Shared support for the map-analysis tests (test_analysis*.cpp).
//
// Map analysis (transitions, singularities, features) on small synthetic maps whose expected
// transitions, singular edges and features are derived here from the geometry of the input:
// - a box is convex with 12 right-angled edges: their tet edges are the only singular edges
//   (boundary, 90°, index −1), they form 12 curves between 8 corner nodes;
// - a prism of k quadrant sectors has a central chain of angle k·90° (index k − 4);
// - an L shape adds one concave (270°, index +1) boundary edge;
// - explicit feature marks are expanded by the definitions in analysis/features.hpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/analysis/map_summary.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/generate/shapes.hpp"
#include "synthetic_maps.hpp"

namespace analysis_test {

using flexhex::analysis::AnalysisOptions;
using flexhex::analysis::computeFeatures;
using flexhex::analysis::computeSingularities;
using flexhex::analysis::computeTransitions;
using flexhex::analysis::FaceTransitions;
using flexhex::analysis::Features;
using flexhex::analysis::MapAnalysis;
using flexhex::analysis::Singularities;
using flexhex::analysis::TransitionOptions;
using flexhex::core::Axis;
using flexhex::core::Direction;
using flexhex::core::EdgeId;
using flexhex::core::ErrorCode;
using flexhex::core::FaceId;
using flexhex::core::HalfFaceId;
using flexhex::core::Rational;
using flexhex::core::Rotation;
using flexhex::core::TetId;
using flexhex::core::Transition;
using flexhex::core::Vec3d;
using flexhex::core::Vec3Q;
using flexhex::core::VertexId;
using flexhex::mesh::SeamlessMap;
using flexhex::mesh::TetMesh;
namespace syn = flexhex::synthetic;
namespace an = flexhex::analysis;

inline constexpr double kPi = std::numbers::pi;

inline SeamlessMap makeBox(int nx, int ny, int nz, bool withFeatures = false) {
  flexhex::generate::BoxOptions o;
  o.nx = nx;
  o.ny = ny;
  o.nz = nz;
  o.withFeatures = withFeatures;
  return flexhex::generate::box(o);
}

inline MapAnalysis analyze(const SeamlessMap& map, bool requireAligned = true) {
  AnalysisOptions o;
  o.requireAligned = requireAligned;
  return an::analyzeMap(map, o);
}

inline bool isExtreme(double x, double n) {
  return x == 0.0 || x == n;
}

/// Tet edges lying on one of the 12 edges of the box [0,nx]×[0,ny]×[0,nz]: both ends share two
/// coordinates that are at the box's extremes.
inline std::vector<EdgeId> boxEdgeEdges(const TetMesh& mesh, const std::array<double, 3>& n) {
  return syn::edgesWhere(mesh, [&](const Vec3d& a, const Vec3d& b) {
    int fixed = 0;
    for (std::size_t i = 0; i < 3; ++i) fixed += a[i] == b[i] && isExtreme(a[i], n[i]);
    return fixed >= 2;
  });
}

inline std::vector<VertexId> boxCorners(const TetMesh& mesh, const std::array<double, 3>& n) {
  return syn::verticesWhere(mesh, [&](const Vec3d& p) {
    return isExtreme(p[0], n[0]) && isExtreme(p[1], n[1]) && isExtreme(p[2], n[2]);
  });
}

/// The single axis along which an edge runs in object space (grid maps), or −1.
inline int objectAxis(const TetMesh& mesh, EdgeId e) {
  const auto& ev = mesh.edgeVertices(e);
  const Vec3d d = mesh.position(ev[1]) - mesh.position(ev[0]);
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (d[static_cast<std::size_t>(i)] == 0.0) continue;
    if (axis >= 0) return -1;
    axis = i;
  }
  return axis;
}

/// The chain structure of a curve: edges.size() + 1 vertices, consecutive vertices joined by the
/// listed edge.
template <class Curve>
inline void expectChain(const TetMesh& mesh, const Curve& c) {
  ASSERT_EQ(c.vertices.size(), c.edges.size() + 1);
  for (std::size_t i = 0; i < c.edges.size(); ++i)
    EXPECT_EQ(mesh.findEdge(c.vertices[i], c.vertices[i + 1]), c.edges[i]) << "link " << i;
}

template <class T>
inline std::vector<T> sorted(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return v;
}

inline std::vector<EdgeId> unionOf(std::vector<EdgeId> a, const std::vector<EdgeId>& b) {
  a.insert(a.end(), b.begin(), b.end());
  syn::sortUnique(a);
  return a;
}

inline std::vector<VertexId> unionOf(std::vector<VertexId> a, const std::vector<VertexId>& b) {
  a.insert(a.end(), b.begin(), b.end());
  syn::sortUnique(a);
  return a;
}

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

/// Expected facts of the feature-free analysis of the box [0,nx]×[0,ny]×[0,nz].
inline void expectBoxSingularities(const SeamlessMap& map, const Singularities& s,
                                   const std::array<double, 3>& n) {
  const TetMesh& mesh = map.mesh;
  const std::vector<EdgeId> expected = boxEdgeEdges(mesh, n);
  ASSERT_EQ(expected.size(), static_cast<std::size_t>(4 * (n[0] + n[1] + n[2])));
  EXPECT_EQ(s.edges, expected);
  for (EdgeId e : mesh.edges()) {
    const bool onBoxEdge = std::binary_search(expected.begin(), expected.end(), e);
    if (onBoxEdge) {
      EXPECT_TRUE(mesh.isBoundary(e));
      EXPECT_EQ(s.index[e], -1) << "edge " << e;
      EXPECT_NEAR(s.angleQuarterTurns[e], 1.0, 1e-9) << "edge " << e;
      EXPECT_TRUE(s.isSingular(e));
    } else {
      EXPECT_EQ(s.index[e], 0) << "edge " << e;
      EXPECT_NEAR(s.angleQuarterTurns[e], mesh.isBoundary(e) ? 2.0 : 4.0, 1e-9) << "edge " << e;
    }
  }
  EXPECT_TRUE(s.unaligned.empty());
  EXPECT_TRUE(s.holonomyMismatch.empty());

  const std::vector<VertexId> corners = boxCorners(mesh, n);
  ASSERT_EQ(corners.size(), 8u);
  EXPECT_EQ(s.nodes, corners);
  for (VertexId v : mesh.vertices())
    EXPECT_EQ(s.isNode[v] != 0, std::binary_search(corners.begin(), corners.end(), v));

  // 12 curves, one per box edge: a chain of n_axis collinear tet edges from corner to corner.
  ASSERT_EQ(s.curves.size(), 12u);
  std::array<int, 3> perAxis{0, 0, 0};
  std::set<std::pair<VertexId, VertexId>> ends;
  for (flexhex::core::SingularCurveId c : s.curves.ids()) {
    const an::SingularCurve& curve = s.curves[c];
    SCOPED_TRACE(testing::Message() << "curve " << c);
    expectChain(mesh, curve);
    EXPECT_EQ(curve.index, -1);
    EXPECT_TRUE(curve.boundary);
    EXPECT_FALSE(curve.closed);
    const int axis = objectAxis(mesh, curve.edges.front());
    ASSERT_GE(axis, 0);
    ++perAxis[static_cast<std::size_t>(axis)];
    EXPECT_EQ(curve.edges.size(), static_cast<std::size_t>(n[static_cast<std::size_t>(axis)]));
    for (EdgeId e : curve.edges) {
      EXPECT_EQ(objectAxis(mesh, e), axis);
      EXPECT_EQ(s.curveOfEdge[e], c);
    }
    EXPECT_TRUE(std::binary_search(corners.begin(), corners.end(), curve.vertices.front()));
    EXPECT_TRUE(std::binary_search(corners.begin(), corners.end(), curve.vertices.back()));
    ends.insert(std::minmax(curve.vertices.front(), curve.vertices.back()));
  }
  EXPECT_EQ(perAxis, (std::array<int, 3>{4, 4, 4}));
  EXPECT_EQ(ends.size(), 12u);  // 12 distinct corner pairs: the 12 box edges
  for (EdgeId e : mesh.edges())
    EXPECT_EQ(s.curveOfEdge[e].isValid(), s.isSingular(e)) << "edge " << e;
}

/// The box's features without explicit marks: boundary faces, the box-edge edges (sharp and
/// creases: their two boundary faces have normals on different axes), the 8 corners (three
/// feature edges), 12 curves and the 6 sides.
inline void expectBoxFeatures(const SeamlessMap& map, const Features& f,
                              const std::array<double, 3>& n, std::uint8_t extraFlags) {
  const TetMesh& mesh = map.mesh;
  EXPECT_EQ(f.faces, syn::boundaryFaces(mesh));
  for (FaceId face : mesh.faces())
    EXPECT_EQ(f.faceFlags[face], mesh.isBoundary(face) ? an::kFeatureBoundary | extraFlags : 0)
        << "face " << face;
  const std::vector<EdgeId> edges = boxEdgeEdges(mesh, n);
  EXPECT_EQ(f.edges, edges);
  for (EdgeId e : mesh.edges()) {
    const bool on = std::binary_search(edges.begin(), edges.end(), e);
    EXPECT_EQ(f.edgeFlags[e], on ? an::kFeatureSharp | an::kFeatureCrease | extraFlags : 0)
        << "edge " << e;
  }
  const std::vector<VertexId> corners = boxCorners(mesh, n);
  EXPECT_EQ(f.vertices, corners);
  for (VertexId v : corners) EXPECT_EQ(f.vertexFlags[v], an::kFeatureImplied | extraFlags);
  EXPECT_EQ(f.curveBreaks, corners);
  ASSERT_EQ(f.curves.size(), 12u);
  for (flexhex::core::FeatureCurveId c : f.curves.ids()) {
    const an::FeatureCurve& curve = f.curves[c];
    expectChain(mesh, curve);
    EXPECT_FALSE(curve.closed);
    const int axis = objectAxis(mesh, curve.edges.front());
    ASSERT_GE(axis, 0);
    EXPECT_EQ(curve.edges.size(), static_cast<std::size_t>(n[static_cast<std::size_t>(axis)]));
    for (EdgeId e : curve.edges) EXPECT_EQ(f.curveOfEdge[e], c);
    EXPECT_TRUE(std::binary_search(corners.begin(), corners.end(), curve.vertices.front()));
    EXPECT_TRUE(std::binary_search(corners.begin(), corners.end(), curve.vertices.back()));
  }
  // Six sides: each surface is all faces of one box side, 2 triangles per unit square.
  ASSERT_EQ(f.surfaces.size(), 6u);
  std::set<std::pair<int, double>> sides;
  for (const an::FeatureSurface& s : f.surfaces) {
    const auto& v0 = mesh.faceVertices(s.faces.front());
    int axis = -1;
    for (int i = 0; i < 3; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const double x = mesh.position(v0[0])[ui];
      if (isExtreme(x, n[ui]) && mesh.position(v0[1])[ui] == x && mesh.position(v0[2])[ui] == x)
        axis = i;
    }
    ASSERT_GE(axis, 0);
    const auto ua = static_cast<std::size_t>(axis);
    const double plane = mesh.position(v0[0])[ua];
    sides.insert({axis, plane});
    const std::vector<FaceId> expected = syn::planeFaces(mesh, axis, plane);
    EXPECT_EQ(sorted(s.faces), expected);
    EXPECT_EQ(s.faces.size(), static_cast<std::size_t>(2 * n[(ua + 1) % 3] * n[(ua + 2) % 3]));
  }
  EXPECT_EQ(sides.size(), 6u);
  EXPECT_TRUE(f.unalignedEdges.empty());
  EXPECT_TRUE(f.unalignedFaces.empty());
}

inline SeamlessMap makePrism(int k, int side, int height, bool withFeatures = false) {
  flexhex::generate::PrismOptions o;
  o.valence = k;
  o.side = side;
  o.height = height;
  o.withFeatures = withFeatures;
  return flexhex::generate::singularPrism(o);
}

/// Edges on the central axis: u = v = 0 at both ends in the chart of a tet containing them
/// (in every sector chart the axis is u = v = 0).
inline std::vector<EdgeId> prismCentralEdges(const SeamlessMap& map) {
  std::vector<EdgeId> out;
  for (EdgeId e : map.mesh.edges()) {
    const auto& ev = map.mesh.edgeVertices(e);
    const TetId t = map.mesh.edgeFan(e).front();
    const Vec3Q& a = map.param(t, ev[0]);
    const Vec3Q& b = map.param(t, ev[1]);
    if (a[0] == 0 && a[1] == 0 && b[0] == 0 && b[1] == 0) out.push_back(e);
  }
  return out;
}

/// Boundary edges of parametric angle 90° in a prism with side a and height h: the vertical
/// outer corner edges (u = v = a at both ends) and the rims of the caps (w ∈ {0, h} and u = a or
/// v = a at both ends), in the chart of a tet containing them.
inline std::vector<EdgeId> prismRightAngleEdges(const SeamlessMap& map, int a, int h) {
  std::vector<EdgeId> out;
  for (EdgeId e : map.mesh.edges()) {
    if (!map.mesh.isBoundary(e)) continue;
    const auto& ev = map.mesh.edgeVertices(e);
    const TetId t = map.mesh.edgeFan(e).front();
    const Vec3Q& p = map.param(t, ev[0]);
    const Vec3Q& q = map.param(t, ev[1]);
    const bool corner = p[0] == a && p[1] == a && q[0] == a && q[1] == a;
    const bool cap = p[2] == q[2] && (p[2] == 0 || p[2] == h);
    const bool rim = cap && ((p[0] == a && q[0] == a) || (p[1] == a && q[1] == a));
    if (corner || rim) out.push_back(e);
  }
  return out;
}

inline std::vector<VertexId> prismOuterCorners(const SeamlessMap& map, int a, int h) {
  return syn::verticesWhere(map.mesh, [&](const Vec3d& p) {
    return std::abs(std::hypot(p[0], p[1]) - a * std::sqrt(2.0)) < 1e-9 &&
           (p[2] == 0.0 || p[2] == static_cast<double>(h));
  });
}

}  // namespace analysis_test
