#include "flexhex/mesh/tet_mesh.hpp"

#include <algorithm>
#include <string>

#include "flexhex/core/array_key.hpp"
#include "flexhex/core/bucket_sort.hpp"
#include "flexhex/core/error.hpp"

namespace flexhex::mesh {
namespace {

template <class T>
std::vector<std::uint32_t> countsToOffsets(const std::vector<std::uint32_t>& counts) {
  std::vector<std::uint32_t> offsets(counts.size() + 1, 0);
  for (std::size_t i = 0; i < counts.size(); ++i) offsets[i + 1] = offsets[i] + counts[i];
  return offsets;
}

/// Whether (a,b,c,d) is an even permutation of the tet's corner order.
bool isEvenPermutation(const std::array<int, 4>& p) {
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (p[i] > p[j]) ++inversions;
  return inversions % 2 == 0;
}

}  // namespace

TetMesh::TetMesh(IdVector<VertexId, Vec3d> positions, IdVector<TetId, TetVertices> tets)
    : positions_(std::move(positions)), tets_(std::move(tets)) {
  // The incidence builders index per-vertex arrays (buckets, counts) by these ids.
  for (TetId t : tets_.ids())
    for (VertexId v : tets_[t])
      if (v.index() >= positions_.size())
        throw core::Error(core::ErrorCode::kInvalidInput,
                          "tet " + std::to_string(t.index()) + " references vertex " +
                              std::to_string(v.index()) + ", but there are only " +
                              std::to_string(positions_.size()) + " vertices");
  buildFaces();
  buildEdges();
  buildVertexAdjacency();
  buildEdgeFans();
}

void TetMesh::buildFaces() {
  struct Entry {
    std::array<std::uint32_t, 3> key;
    HalfFaceId halfFace;
  };
  // Sorted by key, then half-face (bucketed on the smallest vertex: core/bucket_sort.hpp).
  const std::vector<Entry> entries = core::bucketSorted<Entry>(
      positions_.size(),
      [&](auto&& emit) {
        for (TetId t : tets_.ids()) {
          for (int f = 0; f < 4; ++f) {
            std::array<std::uint32_t, 3> key{};
            for (int i = 0; i < 3; ++i) key[i] = tets_[t][kFaceCorners[f][i]].index();
            std::sort(key.begin(), key.end());
            emit(Entry{key, halfFace(t, f)});
          }
        }
      },
      [](const Entry& e) { return e.key[0]; },
      [](const Entry& a, const Entry& b) {
        return !core::keyEqual(a.key, b.key) ? core::keyLess(a.key, b.key)
                                             : a.halfFace < b.halfFace;
      });
  tetFaces_.assign(tets_.size(), {});
  for (std::size_t i = 0; i < entries.size();) {
    std::size_t j = i;
    while (j < entries.size() && core::keyEqual(entries[j].key, entries[i].key)) ++j;
    if (j - i > 2) {
      throw core::Error(core::ErrorCode::kInvalidInput,
                        "non-manifold face (" + std::to_string(entries[i].key[0]) + ", " +
                            std::to_string(entries[i].key[1]) + ", " +
                            std::to_string(entries[i].key[2]) + ") is shared by " +
                            std::to_string(j - i) + " tets");
    }
    std::array<HalfFaceId, 2> hf{entries[i].halfFace, HalfFaceId::invalid()};
    if (j - i == 2) hf[1] = entries[i + 1].halfFace;
    const FaceId face = faceHalfFaces_.push_back(hf);
    faceVertices_.push_back(
        {VertexId(entries[i].key[0]), VertexId(entries[i].key[1]), VertexId(entries[i].key[2])});
    for (std::size_t k = i; k < j; ++k)
      tetFaces_[tetOf(entries[k].halfFace)][localFaceOf(entries[k].halfFace)] = face;
    i = j;
  }
}

void TetMesh::buildEdges() {
  struct Entry {
    std::array<std::uint32_t, 2> key;
    TetId tet;
    int local;
  };
  const std::vector<Entry> entries = core::bucketSorted<Entry>(
      positions_.size(),
      [&](auto&& emit) {
        for (TetId t : tets_.ids()) {
          for (int e = 0; e < 6; ++e) {
            std::uint32_t a = tets_[t][kEdgeCorners[e][0]].index();
            std::uint32_t b = tets_[t][kEdgeCorners[e][1]].index();
            if (a > b) std::swap(a, b);
            emit(Entry{{a, b}, t, e});
          }
        }
      },
      [](const Entry& e) { return e.key[0]; },
      [](const Entry& a, const Entry& b) {
        return !core::keyEqual(a.key, b.key) ? core::keyLess(a.key, b.key) : a.tet < b.tet;
      });
  tetEdges_.assign(tets_.size(), {});
  for (std::size_t i = 0; i < entries.size();) {
    std::size_t j = i;
    while (j < entries.size() && core::keyEqual(entries[j].key, entries[i].key)) ++j;
    const EdgeId edge =
        edgeVertices_.push_back({VertexId(entries[i].key[0]), VertexId(entries[i].key[1])});
    for (std::size_t k = i; k < j; ++k) tetEdges_[entries[k].tet][entries[k].local] = edge;
    i = j;
  }
  edgeBoundary_.assign(edgeVertices_.size(), 0);
  vertexBoundary_.assign(positions_.size(), 0);
  for (FaceId f : faces()) {
    if (!isBoundary(f)) continue;
    const TetId t = tetOf(faceHalfFaces_[f][0]);
    const int lf = localFaceOf(faceHalfFaces_[f][0]);
    for (int e = 0; e < 6; ++e) {
      // Local edges of face lf are those not containing corner lf.
      if (kEdgeCorners[e][0] != lf && kEdgeCorners[e][1] != lf) edgeBoundary_[tetEdges_[t][e]] = 1;
    }
    for (VertexId v : faceVertices_[f]) vertexBoundary_[v] = 1;
  }
}

void TetMesh::buildVertexAdjacency() {
  std::vector<std::uint32_t> counts(positions_.size(), 0);
  for (TetId t : tets_.ids())
    for (VertexId v : tets_[t]) ++counts[v.index()];
  vertexTetOffsets_ = countsToOffsets<TetId>(counts);
  vertexTetList_.assign(vertexTetOffsets_.back(), TetId());
  std::vector<std::uint32_t> fill(vertexTetOffsets_.begin(), vertexTetOffsets_.end() - 1);
  for (TetId t : tets_.ids())
    for (VertexId v : tets_[t]) vertexTetList_[fill[v.index()]++] = t;

  std::fill(counts.begin(), counts.end(), 0);
  for (EdgeId e : edges())
    for (VertexId v : edgeVertices_[e]) ++counts[v.index()];
  vertexEdgeOffsets_ = countsToOffsets<EdgeId>(counts);
  vertexEdgeList_.assign(vertexEdgeOffsets_.back(), EdgeId());
  fill.assign(vertexEdgeOffsets_.begin(), vertexEdgeOffsets_.end() - 1);
  for (EdgeId e : edges())
    for (VertexId v : edgeVertices_[e]) vertexEdgeList_[fill[v.index()]++] = e;
}

void TetMesh::buildEdgeFans() {
  // Count tets per edge.
  std::vector<std::uint32_t> counts(edgeVertices_.size(), 0);
  for (TetId t : tets_.ids())
    for (EdgeId e : tetEdges_[t]) ++counts[e.index()];
  edgeFanOffsets_ = countsToOffsets<TetId>(counts);
  edgeFanTets_.assign(edgeFanOffsets_.back(), TetId());
  for (std::uint32_t& c : counts) c += 1;  // faces: at most one more than tets
  edgeFaceOffsets_ = countsToOffsets<FaceId>(counts);
  edgeFanFaces_.assign(edgeFaceOffsets_.back(), FaceId());

  // Any one tet per edge to start from.
  IdVector<EdgeId, TetId> anyTet(edgeVertices_.size());
  for (TetId t : tets_.ids())
    for (EdgeId e : tetEdges_[t]) anyTet[e] = t;

  // Orientation of a tet relative to an edge (a, b): other corners (c, d) such that
  // (a, b, c, d) is an even permutation of the tet's corner order.
  auto otherCorners = [this](TetId t, VertexId a, VertexId b) {
    const int la = localCorner(t, a);
    const int lb = localCorner(t, b);
    std::array<int, 2> rest{};
    int n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != la && i != lb) rest[n++] = i;
    if (!isEvenPermutation({la, lb, rest[0], rest[1]})) std::swap(rest[0], rest[1]);
    return rest;  // local corners c, d
  };

  for (EdgeId e : edges()) {
    const VertexId a = edgeVertices_[e][0];
    const VertexId b = edgeVertices_[e][1];
    const std::uint32_t n = edgeFanOffsets_[e.index() + 1] - edgeFanOffsets_[e.index()];
    TetId start = anyTet[e];
    if (edgeBoundary_[e]) {
      // Walk backwards (through face (a, b, c)) to the boundary.
      for (std::uint32_t step = 0; step <= n; ++step) {
        const int c = otherCorners(start, a, b)[0];
        const int faceAbc = 6 - localCorner(start, a) - localCorner(start, b) - c;  // opposite d
        const HalfFaceId other = opposite(halfFace(start, faceAbc));
        if (!other.isValid()) break;
        start = tetOf(other);
      }
    }
    TetId* fan = edgeFanTets_.data() + edgeFanOffsets_[e.index()];
    FaceId* fanFaces = edgeFanFaces_.data() + edgeFaceOffsets_[e.index()];
    TetId t = start;
    std::uint32_t k = 0;
    bool reachedBoundary = false;
    for (; k < n; ++k) {
      fan[k] = t;
      const std::array<int, 2> cd = otherCorners(t, a, b);
      // Face (a, b, c) is opposite d; face (a, b, d) is opposite c.
      fanFaces[k] = tetFace(t, cd[1]);
      const HalfFaceId next = opposite(halfFace(t, cd[0]));
      if (!next.isValid()) {
        fanFaces[k + 1] = tetFace(t, cd[0]);
        ++k;
        reachedBoundary = true;
        break;
      }
      t = tetOf(next);
    }
    std::vector<TetId> distinct(fan, fan + k);
    std::sort(distinct.begin(), distinct.end());
    const bool unique = std::adjacent_find(distinct.begin(), distinct.end()) == distinct.end();
    const bool closed = !edgeBoundary_[e] && !reachedBoundary && t == start;
    if (k != n || !unique || (edgeBoundary_[e] ? !reachedBoundary : !closed)) {
      throw core::Error(core::ErrorCode::kInvalidInput,
                        "edge (" + std::to_string(a.index()) + ", " + std::to_string(b.index()) +
                            ") is non-manifold: its tets do not form a single fan");
    }
    if (!edgeBoundary_[e]) fanFaces[n] = FaceId::invalid();
  }
}

int TetMesh::localCorner(TetId t, VertexId v) const {
  for (int i = 0; i < 4; ++i)
    if (tets_[t][i] == v) return i;
  return -1;
}

int TetMesh::localFace(TetId t, FaceId f) const {
  for (int i = 0; i < 4; ++i)
    if (tetFaces_[t][i] == f) return i;
  return -1;
}

int TetMesh::localEdge(TetId t, EdgeId e) const {
  for (int i = 0; i < 6; ++i)
    if (tetEdges_[t][i] == e) return i;
  return -1;
}

HalfFaceId TetMesh::opposite(HalfFaceId h) const {
  const auto& hf = faceHalfFaces_[faceOf(h)];
  return hf[0] == h ? hf[1] : hf[0];
}

std::array<VertexId, 3> TetMesh::halfFaceVertices(HalfFaceId h) const {
  const TetId t = tetOf(h);
  const int f = localFaceOf(h);
  return {tets_[t][kFaceCorners[f][0]], tets_[t][kFaceCorners[f][1]], tets_[t][kFaceCorners[f][2]]};
}

std::span<const TetId> TetMesh::edgeFan(EdgeId e) const {
  const std::uint32_t b = edgeFanOffsets_[e.index()];
  return {edgeFanTets_.data() + b, edgeFanOffsets_[e.index() + 1] - b};
}

std::span<const FaceId> TetMesh::edgeFaces(EdgeId e) const {
  const std::uint32_t b = edgeFaceOffsets_[e.index()];
  const std::uint32_t n = edgeFanOffsets_[e.index() + 1] - edgeFanOffsets_[e.index()];
  return {edgeFanFaces_.data() + b, edgeBoundary_[e] ? n + 1 : n};
}

std::span<const TetId> TetMesh::vertexTets(VertexId v) const {
  const std::uint32_t b = vertexTetOffsets_[v.index()];
  return {vertexTetList_.data() + b, vertexTetOffsets_[v.index() + 1] - b};
}

std::span<const EdgeId> TetMesh::vertexEdges(VertexId v) const {
  const std::uint32_t b = vertexEdgeOffsets_[v.index()];
  return {vertexEdgeList_.data() + b, vertexEdgeOffsets_[v.index() + 1] - b};
}

EdgeId TetMesh::findEdge(VertexId a, VertexId b) const {
  for (EdgeId e : vertexEdges(a)) {
    const auto& ev = edgeVertices_[e];
    if ((ev[0] == a && ev[1] == b) || (ev[0] == b && ev[1] == a)) return e;
  }
  return EdgeId::invalid();
}

FaceId TetMesh::findFace(VertexId a, VertexId b, VertexId c) const {
  std::array<VertexId, 3> key{a, b, c};
  std::sort(key.begin(), key.end());
  for (TetId t : vertexTets(a)) {
    for (int f = 0; f < 4; ++f)
      if (faceVertices_[tetFaces_[t][f]] == key) return tetFaces_[t][f];
  }
  return FaceId::invalid();
}

double TetMesh::signedVolume6(TetId t) const {
  const auto& v = tets_[t];
  return core::tripleProduct(positions_[v[1]] - positions_[v[0]],
                             positions_[v[2]] - positions_[v[0]],
                             positions_[v[3]] - positions_[v[0]]);
}

std::string faceName(const TetMesh& mesh, FaceId f) {
  const auto& v = mesh.faceVertices(f);
  return "face (" + std::to_string(v[0].index()) + ", " + std::to_string(v[1].index()) + ", " +
         std::to_string(v[2].index()) + ")";
}

std::string edgeName(const TetMesh& mesh, EdgeId e) {
  const auto& v = mesh.edgeVertices(e);
  return "edge (" + std::to_string(v[0].index()) + ", " + std::to_string(v[1].index()) + ")";
}

}  // namespace flexhex::mesh
