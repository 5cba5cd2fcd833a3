#pragma once
// Internal to trace/: a tet mesh with exact per-tet charts that can be refined by edge splits
// while walls are traced (DESIGN §3.3 "From scratch"). Only edge splits are used, so the mesh
// stays conforming and every split point has one rational ratio along its edge, valid in
// every chart (the map is affine per tet and transitions are affine). Tets keep the chart of
// the input tet they descend from, so transitions between tets are those of the input.

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/core/transition.hpp"
#include "flexhex/mesh/seamless_map.hpp"

namespace flexhex::trace::detail {

using core::Rational;
using core::Vec3d;
using core::Vec3Q;

using Index = std::uint32_t;
inline constexpr Index kNone = ~Index{0};

inline std::uint64_t edgeKey(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t{a} << 32) | b;
}

struct FaceKey {
  std::array<Index, 3> v;
  friend bool operator==(const FaceKey&, const FaceKey&) = default;
};
FaceKey faceKey(Index a, Index b, Index c);
struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const {
    std::uint64_t h = k.v[0];
    h = h * 0x9E3779B97F4A7C15ULL ^ k.v[1];
    h = h * 0x9E3779B97F4A7C15ULL ^ k.v[2];
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

/// What a face carries: wall (with the parametric distance its front had travelled) and
/// whether it refines an explicit feature face of the input.
struct FaceAttr {
  bool wall = false;
  bool explicitFeature = false;
  double distance = 0;
};

/// Edge flags: edges a wall front may not cross, and refinements of explicit feature edges.
enum EdgeFlag : std::uint8_t { kEdgeBlocking = 1, kEdgeExplicitFeature = 2 };

class RefinableMesh {
 public:
  /// `map` and `analysis` must outlive the mesh (their parameters and transitions are read,
  /// not copied).
  RefinableMesh(const mesh::SeamlessMap& map, const analysis::MapAnalysis& analysis);

  [[nodiscard]] std::size_t numTets() const { return verts_.size(); }
  [[nodiscard]] std::size_t numVertices() const { return positions_.size(); }
  [[nodiscard]] std::size_t numLiveTets() const { return liveTets_; }
  [[nodiscard]] std::size_t numSplits() const { return splits_.size(); }
  [[nodiscard]] bool alive(Index t) const { return alive_[t] != 0; }
  /// The two tets a split tet was replaced by.
  [[nodiscard]] const std::array<Index, 2>& children(Index t) const { return children_[t]; }
  [[nodiscard]] const std::array<Index, 4>& tetVertices(Index t) const { return verts_[t]; }
  [[nodiscard]] Index chart(Index t) const { return chart_[t]; }
  /// Input tets read the input's parameters (they are never changed, only replaced by
  /// children), so tracing does not copy the map's exact parameters.
  /// (A copy: the input's parameters are packed, mesh::ParamStore.)
  [[nodiscard]] const mesh::TetParams params(Index t) const {
    return t < numInputTets_ ? input_.params[core::TetId(t)] : params_[t - numInputTets_];
  }
  /// Parameter of vertex v (a corner of t) in t's chart.
  [[nodiscard]] const Vec3Q param(Index t, Index v) const;
  [[nodiscard]] const Vec3d& position(Index v) const { return positions_[v]; }

  /// Live tets with corner v.
  [[nodiscard]] const std::vector<Index>& tetsAt(Index v) const { return vertexTets_[v]; }
  /// Live tets that contain both a and b (unordered).
  void tetsWithEdge(Index a, Index b, std::vector<Index>& out) const;
  /// The live tet other than `not_` containing face (a, b, c), or kNone (boundary).
  [[nodiscard]] Index tetAcross(Index a, Index b, Index c, Index not_) const;
  /// The current pieces of the input/earlier edge (a, b) after later splits.
  void subEdges(Index a, Index b, std::vector<std::array<Index, 2>>& out) const;

  /// Splits edge (a, b) at the point a + s·(b − a), 0 < s < 1, in every live tet containing
  /// it. Attributes of the edge and of the faces containing it pass to the pieces. Returns
  /// the new vertex.
  Index splitEdge(Index a, Index b, const Rational& s);

  /// Transition from chart c1 to chart c2 (input tets; identity if equal). Only defined for
  /// charts of tets that share a face, which is all that adjacent refined tets can have.
  /// Read from the analysis' per-half-face table, not copied per face.
  [[nodiscard]] core::Transition transition(Index c1, Index c2) const;
  [[nodiscard]] core::Rotation rotation(Index c1, Index c2) const;
  [[nodiscard]] bool isIdentity(Index c1, Index c2) const;

  FaceAttr* faceAttr(Index a, Index b, Index c);
  FaceAttr& faceAttrOrInsert(Index a, Index b, Index c) { return faces_[faceKey(a, b, c)]; }
  [[nodiscard]] bool isWall(Index a, Index b, Index c) const;
  [[nodiscard]] std::uint8_t edgeFlags(Index a, Index b) const;
  void setEdgeFlags(Index a, Index b, std::uint8_t flags) { edges_[edgeKey(a, b)] |= flags; }
  [[nodiscard]] const std::unordered_map<FaceKey, FaceAttr, FaceKeyHash>& faces() const {
    return faces_;
  }
  [[nodiscard]] const std::unordered_map<std::uint64_t, std::uint8_t>& edges() const {
    return edges_;
  }

 private:
  /// The input tet's half-face towards input tet c2 (c1 ≠ c2, adjacent).
  [[nodiscard]] core::HalfFaceId halfFaceBetween(Index c1, Index c2) const;

  const mesh::SeamlessMap& input_;
  const analysis::FaceTransitions& inputTransitions_;
  Index numInputTets_ = 0;
  std::vector<Vec3d> positions_;
  std::vector<std::array<Index, 4>> verts_;
  std::vector<mesh::TetParams> params_;  ///< of the tets made by splits (index − numInputTets_)
  std::vector<Index> chart_;
  std::vector<std::uint8_t> alive_;
  std::vector<std::array<Index, 2>> children_;  ///< {kNone, kNone} while alive
  std::size_t liveTets_ = 0;
  std::vector<std::vector<Index>> vertexTets_;  ///< live tets per vertex
  std::unordered_map<std::uint64_t, Index> splits_;
  std::unordered_map<FaceKey, FaceAttr, FaceKeyHash> faces_;
  std::unordered_map<std::uint64_t, std::uint8_t> edges_;
};

}  // namespace flexhex::trace::detail
