#include "flexhex/analysis/features.hpp"

#include "flexhex/analysis/detail/edge_chains.hpp"

#include <algorithm>
#include <numeric>
#include <queue>
#include <unordered_map>

namespace flexhex::analysis {
namespace {

using core::Axis;
using core::Rotation;
using core::TetId;
using mesh::TetMesh;

Axis rotateAxis(Rotation r, Axis a) {
  return r.apply(core::Direction(a, true)).axis();
}

/// Rotation taking directions in the chart of `to`... found by a breadth-first walk through
/// the tets around vertex v (across faces containing v), from `from` to the first tet that
/// satisfies `accept`. Returns the tet reached and the rotation mapping its chart's
/// directions into the chart of `from`.
template <class Accept>
std::optional<std::pair<TetId, Rotation>> walkVertexStar(const mesh::SeamlessMap& map,
                                                         const FaceTransitions& transitions,
                                                         VertexId v, TetId from, Accept accept) {
  const TetMesh& mesh = map.mesh;
  std::unordered_map<std::uint32_t, Rotation> toRoot;  // chart(t) → chart(from)
  std::queue<TetId> queue;
  toRoot.emplace(from.index(), Rotation::identity());
  queue.push(from);
  while (!queue.empty()) {
    const TetId t = queue.front();
    queue.pop();
    const Rotation r = toRoot.at(t.index());
    if (accept(t)) return std::pair(t, r);
    const int c = mesh.localCorner(t, v);
    for (int f = 0; f < 4; ++f) {
      if (f == c) continue;
      const core::HalfFaceId h = TetMesh::halfFace(t, f);
      const core::HalfFaceId o = mesh.opposite(h);
      if (!o.isValid()) continue;
      const TetId u = TetMesh::tetOf(o);
      if (toRoot.contains(u.index())) continue;
      // across(o) maps chart(u) → chart(t); then chart(t) → chart(from).
      toRoot.emplace(u.index(), transitions.rotationAcross(o).then(r));
      queue.push(u);
    }
  }
  return std::nullopt;
}

/// Union-find over face indices.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace

std::optional<Axis> faceNormalAxis(const mesh::SeamlessMap& map, FaceId f, TetId t) {
  const auto& v = map.mesh.faceVertices(f);
  const core::Vec3Q& a = map.param(t, v[0]);
  const core::Vec3Q& b = map.param(t, v[1]);
  const core::Vec3Q& c = map.param(t, v[2]);
  for (int i = 0; i < 3; ++i)
    if (a[i] == b[i] && a[i] == c[i]) return core::axisFromIndex(i);
  return std::nullopt;
}

Features computeFeatures(const mesh::SeamlessMap& map, const FaceTransitions& transitions,
                         const Singularities& sing) {
  const TetMesh& mesh = map.mesh;
  Features out;
  out.faceFlags.assign(mesh.numFaces(), 0);
  out.edgeFlags.assign(mesh.numEdges(), 0);
  out.vertexFlags.assign(mesh.numVertices(), 0);
  out.isCurveBreak.assign(mesh.numVertices(), 0);
  out.isSingularBreak.assign(mesh.numVertices(), 0);
  out.curveOfEdge.assign(mesh.numEdges(), FeatureCurveId::invalid());
  out.surfaceOfFace.assign(mesh.numFaces(), FeatureSurfaceId::invalid());

  // Faces.
  for (FaceId f : map.features.faces) out.faceFlags[f] |= kFeatureExplicit;
  for (FaceId f : mesh.faces())
    if (mesh.isBoundary(f)) out.faceFlags[f] |= kFeatureBoundary;

  // Edges.
  for (EdgeId e : map.features.edges) out.edgeFlags[e] |= kFeatureExplicit;
  for (EdgeId e : mesh.edges()) {
    if (mesh.isBoundary(e) && sing.index[e] != 0) out.edgeFlags[e] |= kFeatureSharp;
    const auto fan = mesh.edgeFan(e);
    const auto faces = mesh.edgeFaces(e);
    int count = 0;
    for (FaceId f : faces) count += out.faceFlags[f] != 0;
    if (count != 0 && count != 2) out.edgeFlags[e] |= kFeatureImplied;
    if (count != 2) continue;
    // Crease test: normal axes of the two feature faces in the chart of fan[0]. Face k lies
    // between fan[k-1] and fan[k]; walk the fan accumulating chart(fan[k]) → chart(fan[0]).
    std::vector<Axis> axes;
    Rotation toFirst;
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const std::size_t tk = std::min(k, fan.size() - 1);
      if (k > 0 && k < fan.size()) {
        // Entering fan[k] from fan[k-1] through faces[k].
        const int lf = mesh.localFace(fan[k], faces[k]);
        toFirst = transitions.rotationAcross(TetMesh::halfFace(fan[k], lf)).then(toFirst);
      }
      if (out.faceFlags[faces[k]] == 0) continue;
      const std::optional<Axis> a = faceNormalAxis(map, faces[k], fan[tk]);
      if (!a) break;  // reported by the alignment check below
      axes.push_back(rotateAxis(toFirst, *a));
    }
    if (axes.size() == 2 && axes[0] != axes[1]) out.edgeFlags[e] |= kFeatureCrease;
  }

  // Vertices.
  for (VertexId v : map.features.vertices) out.vertexFlags[v] |= kFeatureExplicit;
  core::IdVector<VertexId, std::vector<EdgeId>> featureEdgesAt(mesh.numVertices());
  for (EdgeId e : mesh.edges())
    if (out.edgeFlags[e] != 0)
      for (VertexId v : mesh.edgeVertices(e)) featureEdgesAt[v].push_back(e);
  for (VertexId v : mesh.vertices()) {
    const std::size_t n = featureEdgesAt[v].size();
    if (n != 0 && n != 2) out.vertexFlags[v] |= kFeatureImplied;
  }

  for (FaceId f : mesh.faces())
    if (out.faceFlags[f]) out.faces.push_back(f);
  for (EdgeId e : mesh.edges())
    if (out.edgeFlags[e]) out.edges.push_back(e);
  for (VertexId v : mesh.vertices())
    if (out.vertexFlags[v]) out.vertices.push_back(v);

  // Alignment.
  for (EdgeId e : out.edges)
    if (!edgeDirection(map, e, mesh.edgeFan(e).front())) out.unalignedEdges.push_back(e);
  for (FaceId f : out.faces)
    if (!faceNormalAxis(map, f, TetMesh::tetOf(mesh.faceHalfFaces(f)[0])))
      out.unalignedFaces.push_back(f);

  // Curve break points.
  for (VertexId v : mesh.vertices()) {
    const auto& fe = featureEdgesAt[v];
    if (fe.empty()) continue;
    const bool featureVertex = out.vertexFlags[v] != 0;
    bool singularTouch = false;
    for (EdgeId e : mesh.vertexEdges(v)) {
      if (sing.index[e] != 0 && out.edgeFlags[e] == 0) {
        singularTouch = true;
        break;
      }
    }
    bool axisChange = false, sameAxis = false;
    if (!featureVertex && fe.size() == 2) {
      // Compare the two edges' axes in a common chart.
      const TetId t0 = mesh.edgeFan(fe[0]).front();
      const auto d0 = edgeDirection(map, fe[0], t0);
      const auto reached = walkVertexStar(map, transitions, v, t0,
                                          [&](TetId t) { return mesh.localEdge(t, fe[1]) >= 0; });
      if (d0 && reached) {
        const auto d1 = edgeDirection(map, fe[1], reached->first);
        if (d1) {
          axisChange = d0->axis() != rotateAxis(reached->second, d1->axis());
          sameAxis = !axisChange;
        }
      }
    }
    const bool isBreak = featureVertex || singularTouch || axisChange;
    if (singularTouch && sameAxis) out.isSingularBreak[v] = 1;
    if (isBreak) {
      out.isCurveBreak[v] = 1;
      out.curveBreaks.push_back(v);
    }
  }

  // Curves.
  core::IdVector<EdgeId, std::uint32_t> chainOf;
  for (EdgeChain& chain :
       traceEdgeChains(mesh, out.edges, featureEdgesAt, out.isCurveBreak, chainOf)) {
    const FeatureCurveId id =
        out.curves.push_back({std::move(chain.edges), std::move(chain.vertices), chain.closed});
    for (EdgeId e : out.curves[id].edges) out.curveOfEdge[e] = id;
  }

  // Surfaces.
  DisjointSets sets(mesh.numFaces());
  for (EdgeId e : mesh.edges()) {
    if (out.edgeFlags[e] != 0 || sing.index[e] != 0) continue;
    FaceId first = FaceId::invalid();
    for (FaceId f : mesh.edgeFaces(e)) {
      if (!out.faceFlags[f]) continue;
      if (first.isValid())
        sets.unite(first.index(), f.index());
      else
        first = f;
    }
  }
  std::unordered_map<std::size_t, FeatureSurfaceId> rootToSurface;
  for (FaceId f : out.faces) {
    const std::size_t root = sets.find(f.index());
    auto [it, inserted] =
        rootToSurface.try_emplace(root, FeatureSurfaceId::fromIndex(out.surfaces.size()));
    if (inserted) out.surfaces.emplace_back();
    out.surfaces[it->second].faces.push_back(f);
    out.surfaceOfFace[f] = it->second;
  }
  return out;
}

}  // namespace flexhex::analysis
