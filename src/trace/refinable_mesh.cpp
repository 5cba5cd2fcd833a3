// Edge-split refinement of a tet mesh with exact charts (see refinable_mesh.hpp).
#include "refinable_mesh.hpp"

#include <algorithm>

#include "flexhex/core/error.hpp"

namespace flexhex::trace::detail {

FaceKey faceKey(Index a, Index b, Index c) {
  std::array<Index, 3> v{a, b, c};
  std::sort(v.begin(), v.end());
  return FaceKey{v};
}

RefinableMesh::RefinableMesh(const mesh::SeamlessMap& map, const analysis::MapAnalysis& analysis)
    : input_(map),
      inputTransitions_(analysis.transitions),
      numInputTets_(static_cast<Index>(map.mesh.numTets())) {
  const mesh::TetMesh& m = map.mesh;
  positions_.reserve(m.numVertices());
  for (core::VertexId v : m.vertices()) positions_.push_back(m.position(v));
  verts_.reserve(m.numTets());
  vertexTets_.resize(m.numVertices());
  for (core::TetId t : m.tets()) {
    std::array<Index, 4> tv{};
    for (int c = 0; c < 4; ++c) {
      tv[c] = m.tetVertices(t)[c].index();
      vertexTets_[tv[c]].push_back(t.index());
    }
    verts_.push_back(tv);
    chart_.push_back(t.index());
    alive_.push_back(1);
    children_.push_back({kNone, kNone});
  }
  liveTets_ = verts_.size();
}

const Vec3Q RefinableMesh::param(Index t, Index v) const {
  for (int c = 0; c < 4; ++c) {
    if (verts_[t][c] != v) continue;
    return t < numInputTets_ ? input_.params.corner(core::TetId(t), c)
                             : params_[t - numInputTets_][c];
  }
  throw core::Error(core::ErrorCode::kInternal, "trace: vertex is not a corner of the tet");
}

void RefinableMesh::tetsWithEdge(Index a, Index b, std::vector<Index>& out) const {
  out.clear();
  for (Index t : vertexTets_[a]) {
    const auto& v = verts_[t];
    if (v[0] == b || v[1] == b || v[2] == b || v[3] == b) out.push_back(t);
  }
}

Index RefinableMesh::tetAcross(Index a, Index b, Index c, Index not_) const {
  for (Index t : vertexTets_[a]) {
    if (t == not_) continue;
    const auto& v = verts_[t];
    const auto has = [&](Index x) { return v[0] == x || v[1] == x || v[2] == x || v[3] == x; };
    if (has(b) && has(c)) return t;
  }
  return kNone;
}

void RefinableMesh::subEdges(Index a, Index b, std::vector<std::array<Index, 2>>& out) const {
  // Iterative: an edge can be split many times.
  std::vector<std::array<Index, 2>> stack{{a, b}};
  while (!stack.empty()) {
    const auto e = stack.back();
    stack.pop_back();
    const auto it = splits_.find(edgeKey(e[0], e[1]));
    if (it == splits_.end()) {
      out.push_back(e);
    } else {
      stack.push_back({it->second, e[1]});
      stack.push_back({e[0], it->second});
    }
  }
}

Index RefinableMesh::splitEdge(Index a, Index b, const Rational& s) {
  core::require(s > 0 && s < 1, "trace: edge split strictly inside the edge");
  const Index m = static_cast<Index>(positions_.size());
  const double sd = s.get_d();
  positions_.push_back(positions_[a] + (positions_[b] - positions_[a]) * sd);
  vertexTets_.emplace_back();

  std::vector<Index> around;
  tetsWithEdge(a, b, around);
  core::require(!around.empty(), "trace: split of an edge that is in no tet");
  std::vector<Index> thirdVertices;
  for (Index t : around) {
    const auto v = verts_[t];
    const mesh::TetParams p = params(t);
    int ca = -1, cb = -1;
    for (int c = 0; c < 4; ++c) {
      if (v[c] == a) ca = c;
      if (v[c] == b) cb = c;
      if (v[c] != a && v[c] != b) thirdVertices.push_back(v[c]);
    }
    const Vec3Q pm = p[ca] + (p[cb] - p[ca]) * s;
    // Child 1 replaces b by m, child 2 replaces a by m: same corner order, same orientation.
    for (int child = 0; child < 2; ++child) {
      auto cv = v;
      auto cp = p;
      const int replaced = child == 0 ? cb : ca;
      cv[replaced] = m;
      cp[replaced] = pm;
      const Index id = static_cast<Index>(verts_.size());
      verts_.push_back(cv);
      params_.push_back(cp);
      chart_.push_back(chart_[t]);
      alive_.push_back(1);
      children_.push_back({kNone, kNone});
      children_[t][static_cast<std::size_t>(child)] = id;
      for (Index x : cv) vertexTets_[x].push_back(id);
    }
    alive_[t] = 0;
    for (Index x : v) {
      auto& list = vertexTets_[x];
      list.erase(std::find(list.begin(), list.end(), t));
    }
  }
  liveTets_ += around.size();

  if (const auto it = edges_.find(edgeKey(a, b)); it != edges_.end()) {
    const std::uint8_t flags = it->second;
    edges_.erase(it);
    edges_[edgeKey(a, m)] |= flags;
    edges_[edgeKey(m, b)] |= flags;
  }
  std::sort(thirdVertices.begin(), thirdVertices.end());
  thirdVertices.erase(std::unique(thirdVertices.begin(), thirdVertices.end()), thirdVertices.end());
  for (Index c : thirdVertices) {
    const auto it = faces_.find(faceKey(a, b, c));
    if (it == faces_.end()) continue;
    const FaceAttr attr = it->second;
    faces_.erase(it);
    faces_[faceKey(a, m, c)] = attr;
    faces_[faceKey(m, b, c)] = attr;
  }
  splits_.emplace(edgeKey(a, b), m);
  return m;
}

core::HalfFaceId RefinableMesh::halfFaceBetween(Index c1, Index c2) const {
  const mesh::TetMesh& m = input_.mesh;
  for (int lf = 0; lf < 4; ++lf) {
    const core::HalfFaceId h = mesh::TetMesh::halfFace(core::TetId(c1), lf);
    const core::HalfFaceId o = m.opposite(h);
    if (o.isValid() && mesh::TetMesh::tetOf(o).index() == c2) return h;
  }
  throw core::Error(core::ErrorCode::kInternal,
                    "trace: transition between charts of non-adjacent tets");
}

core::Transition RefinableMesh::transition(Index c1, Index c2) const {
  if (c1 == c2) return core::Transition::identity();
  return inputTransitions_.across(halfFaceBetween(c1, c2));
}

core::Rotation RefinableMesh::rotation(Index c1, Index c2) const {
  if (c1 == c2) return {};
  return inputTransitions_.rotationAcross(halfFaceBetween(c1, c2));
}

bool RefinableMesh::isIdentity(Index c1, Index c2) const {
  return c1 == c2 || inputTransitions_.isIdentityAcross(halfFaceBetween(c1, c2));
}

FaceAttr* RefinableMesh::faceAttr(Index a, Index b, Index c) {
  const auto it = faces_.find(faceKey(a, b, c));
  return it == faces_.end() ? nullptr : &it->second;
}

bool RefinableMesh::isWall(Index a, Index b, Index c) const {
  const auto it = faces_.find(faceKey(a, b, c));
  return it != faces_.end() && it->second.wall;
}

std::uint8_t RefinableMesh::edgeFlags(Index a, Index b) const {
  const auto it = edges_.find(edgeKey(a, b));
  return it == edges_.end() ? 0 : it->second;
}

}  // namespace flexhex::trace::detail
