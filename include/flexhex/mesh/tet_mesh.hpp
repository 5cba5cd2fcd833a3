#pragma once
/// Tetrahedral mesh topology in flat arrays (DESIGN §2).
///
/// Local numbering inside a tet with corners 0..3 (positively oriented: det(p1−p0, p2−p0,
/// p3−p0) > 0): local face f is opposite corner f, listed with outward orientation in
/// kFaceCorners[f]; local edge e joins kEdgeCorners[e]. A half-face is (tet, local face),
/// id 4·tet + f.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "flexhex/core/id.hpp"
#include "flexhex/core/id_vector.hpp"
#include "flexhex/core/vec3.hpp"

namespace flexhex::mesh {

using core::EdgeId;
using core::FaceId;
using core::HalfFaceId;
using core::IdVector;
using core::TetId;
using core::Vec3d;
using core::VertexId;

inline constexpr std::array<std::array<int, 3>, 4> kFaceCorners{
    {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}};
inline constexpr std::array<std::array<int, 2>, 6> kEdgeCorners{
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

using TetVertices = std::array<VertexId, 4>;

class TetMesh {
 public:
  TetMesh() = default;
  /// Builds all adjacency. Vertex ids in `tets` must be valid and distinct per tet (the reader
  /// checks this with line numbers first). Throws core::Error(kInvalidInput) if a face is
  /// shared by more than two tets. O(n log n).
  TetMesh(IdVector<VertexId, Vec3d> positions, IdVector<TetId, TetVertices> tets);

  [[nodiscard]] std::size_t numVertices() const { return positions_.size(); }
  [[nodiscard]] std::size_t numTets() const { return tets_.size(); }
  [[nodiscard]] std::size_t numFaces() const { return faceHalfFaces_.size(); }
  [[nodiscard]] std::size_t numEdges() const { return edgeVertices_.size(); }
  [[nodiscard]] core::IdRange<VertexId> vertices() const { return positions_.ids(); }
  [[nodiscard]] core::IdRange<TetId> tets() const { return tets_.ids(); }
  [[nodiscard]] core::IdRange<FaceId> faces() const { return faceHalfFaces_.ids(); }
  [[nodiscard]] core::IdRange<EdgeId> edges() const { return edgeVertices_.ids(); }

  [[nodiscard]] const Vec3d& position(VertexId v) const { return positions_[v]; }
  [[nodiscard]] const IdVector<VertexId, Vec3d>& positions() const { return positions_; }
  [[nodiscard]] const TetVertices& tetVertices(TetId t) const { return tets_[t]; }
  [[nodiscard]] FaceId tetFace(TetId t, int localFace) const { return tetFaces_[t][localFace]; }
  [[nodiscard]] EdgeId tetEdge(TetId t, int localEdge) const { return tetEdges_[t][localEdge]; }
  /// Local corner index of v in t, or −1.
  [[nodiscard]] int localCorner(TetId t, VertexId v) const;
  /// Local face of t equal to f, or −1.
  [[nodiscard]] int localFace(TetId t, FaceId f) const;
  /// Local edge of t equal to e, or −1.
  [[nodiscard]] int localEdge(TetId t, EdgeId e) const;

  static HalfFaceId halfFace(TetId t, int localFace) {
    return HalfFaceId(4 * t.index() + static_cast<std::uint32_t>(localFace));
  }
  static TetId tetOf(HalfFaceId h) { return TetId(h.index() / 4); }
  static int localFaceOf(HalfFaceId h) { return static_cast<int>(h.index() % 4); }
  [[nodiscard]] FaceId faceOf(HalfFaceId h) const { return tetFace(tetOf(h), localFaceOf(h)); }
  /// The other side of h, invalid on the boundary.
  [[nodiscard]] HalfFaceId opposite(HalfFaceId h) const;
  /// Corners of a half-face, outward from its tet.
  [[nodiscard]] std::array<VertexId, 3> halfFaceVertices(HalfFaceId h) const;

  /// Both half-faces of f; [1] is invalid for a boundary face. [0] has the smaller tet id.
  [[nodiscard]] const std::array<HalfFaceId, 2>& faceHalfFaces(FaceId f) const {
    return faceHalfFaces_[f];
  }
  [[nodiscard]] bool isBoundary(FaceId f) const { return !faceHalfFaces_[f][1].isValid(); }
  /// Vertices of f in ascending id order.
  [[nodiscard]] const std::array<VertexId, 3>& faceVertices(FaceId f) const {
    return faceVertices_[f];
  }
  /// Vertices of e in ascending id order.
  [[nodiscard]] const std::array<VertexId, 2>& edgeVertices(EdgeId e) const {
    return edgeVertices_[e];
  }
  [[nodiscard]] bool isBoundary(EdgeId e) const { return edgeBoundary_[e] != 0; }
  [[nodiscard]] bool isBoundary(VertexId v) const { return vertexBoundary_[v] != 0; }

  /// Tets around e in rotational order: consecutive tets share a face containing e. For a
  /// boundary edge the first and last tets have a boundary face containing e; for an interior
  /// edge the fan is closed (last shares a face with first). Orientation: right-handed about
  /// the edge direction from edgeVertices(e)[0] to [1].
  [[nodiscard]] std::span<const TetId> edgeFan(EdgeId e) const;
  /// Faces around e, in the order of edgeFan: face i lies between fan tets i−1 and i (for an
  /// interior edge, face 0 lies between the last and the first tet). A boundary edge has one
  /// more face than tets.
  [[nodiscard]] std::span<const FaceId> edgeFaces(EdgeId e) const;
  [[nodiscard]] std::span<const TetId> vertexTets(VertexId v) const;
  [[nodiscard]] std::span<const EdgeId> vertexEdges(VertexId v) const;

  /// The edge joining a and b, or invalid.
  [[nodiscard]] EdgeId findEdge(VertexId a, VertexId b) const;
  /// The face with corners a, b, c (any order), or invalid.
  [[nodiscard]] FaceId findFace(VertexId a, VertexId b, VertexId c) const;

  /// Signed object-space volume ×6 of t.
  [[nodiscard]] double signedVolume6(TetId t) const;

 private:
  void buildFaces();
  void buildEdges();
  void buildVertexAdjacency();
  void buildEdgeFans();

  IdVector<VertexId, Vec3d> positions_;
  IdVector<TetId, TetVertices> tets_;
  IdVector<TetId, std::array<FaceId, 4>> tetFaces_;
  IdVector<TetId, std::array<EdgeId, 6>> tetEdges_;
  IdVector<FaceId, std::array<HalfFaceId, 2>> faceHalfFaces_;
  IdVector<FaceId, std::array<VertexId, 3>> faceVertices_;
  IdVector<EdgeId, std::array<VertexId, 2>> edgeVertices_;
  IdVector<EdgeId, std::uint8_t> edgeBoundary_;
  IdVector<VertexId, std::uint8_t> vertexBoundary_;
  // CSR adjacency.
  std::vector<std::uint32_t> edgeFanOffsets_;
  std::vector<TetId> edgeFanTets_;
  std::vector<std::uint32_t> edgeFaceOffsets_;
  std::vector<FaceId> edgeFanFaces_;
  std::vector<std::uint32_t> vertexTetOffsets_;
  std::vector<TetId> vertexTetList_;
  std::vector<std::uint32_t> vertexEdgeOffsets_;
  std::vector<EdgeId> vertexEdgeList_;
};

/// "face (a, b, c)" / "edge (a, b)": how messages name mesh elements (ascending vertex ids).
[[nodiscard]] std::string faceName(const TetMesh& mesh, FaceId f);
[[nodiscard]] std::string edgeName(const TetMesh& mesh, EdgeId e);

}  // namespace flexhex::mesh
