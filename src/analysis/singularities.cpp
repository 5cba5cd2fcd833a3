#include "flexhex/analysis/singularities.hpp"

#include "flexhex/analysis/edge_chains.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flexhex/core/error.hpp"

namespace flexhex::analysis {
namespace {

using core::Direction;
using core::TetId;
using core::Vec3d;
using mesh::TetMesh;

/// Dihedral angle of tet t at its edge (a, b), in t's chart.
double dihedralAngle(const mesh::SeamlessMap& map, TetId t, VertexId a, VertexId b) {
  const TetMesh& mesh = map.mesh;
  const int la = mesh.localCorner(t, a), lb = mesh.localCorner(t, b);
  int lc = -1, ld = -1;
  for (int i = 0; i < 4; ++i) {
    if (i == la || i == lb) continue;
    (lc < 0 ? lc : ld) = i;
  }
  // The face normals e×c and e×d are computed exactly and only then rounded: refined meshes
  // (traced walls) have sliver tets for which rounding the corners first, or projecting in
  // doubles, loses the angle entirely. Their angle is the dihedral angle at e.
  const auto& p = map.params[t];
  const core::Vec3Q e = p[lb] - p[la];
  // Scaled exactly to unit size before they are rounded: on cascades of slivers the normals
  // get smaller than a double can hold (and their products sooner).
  const auto unit = [](core::Vec3Q q) {
    core::Rational m = 0;
    for (std::size_t i = 0; i < 3; ++i) m = std::max(m, core::Rational(abs(q[i])));
    if (sgn(m) != 0)
      for (std::size_t i = 0; i < 3; ++i) q[i] /= m;
    return core::toDouble(q);
  };
  const Vec3d c = unit(core::cross(e, core::Vec3Q(p[lc] - p[la])));
  const Vec3d d = unit(core::cross(e, core::Vec3Q(p[ld] - p[la])));
  const Vec3d x = core::cross(c, d);
  return std::atan2(std::sqrt(core::dot(x, x)), core::dot(c, d));
}

}  // namespace

double dihedralQuarterTurns(const mesh::SeamlessMap& map, TetId t, EdgeId e) {
  const auto& ev = map.mesh.edgeVertices(e);
  return dihedralAngle(map, t, ev[0], ev[1]) / (std::numbers::pi / 2);
}

std::optional<Direction> edgeDirection(const mesh::SeamlessMap& map, EdgeId e, TetId t) {
  const auto& ev = map.mesh.edgeVertices(e);
  const core::Vec3Q d = map.param(t, ev[1]) - map.param(t, ev[0]);
  int nonzero = -1;
  for (int i = 0; i < 3; ++i) {
    if (sgn(d[i]) != 0) {
      if (nonzero >= 0) return std::nullopt;
      nonzero = i;
    }
  }
  if (nonzero < 0) return std::nullopt;
  return Direction(core::axisFromIndex(nonzero), sgn(d[nonzero]) > 0);
}

Transition edgeHolonomy(const mesh::SeamlessMap& map, const FaceTransitions& transitions,
                        EdgeId e) {
  const TetMesh& mesh = map.mesh;
  const auto fan = mesh.edgeFan(e);
  const auto faces = mesh.edgeFaces(e);
  Transition total;
  for (std::size_t k = 0; k < fan.size(); ++k) {
    // Face k+1 (cyclically) lies between fan[k] and fan[k+1].
    const core::FaceId f = faces[(k + 1) % fan.size()];
    const int lf = mesh.localFace(fan[k], f);
    total = total.then(transitions.across(TetMesh::halfFace(fan[k], lf)));
  }
  return total;
}

Singularities computeSingularities(const mesh::SeamlessMap& map,
                                   const FaceTransitions& transitions) {
  const TetMesh& mesh = map.mesh;
  Singularities s;
  s.index.assign(mesh.numEdges(), 0);
  s.angleQuarterTurns.assign(mesh.numEdges(), 0.0);
  s.curveOfEdge.assign(mesh.numEdges(), SingularCurveId::invalid());
  s.isNode.assign(mesh.numVertices(), 0);

  constexpr double kQuarter = std::numbers::pi / 2;
  for (EdgeId e : mesh.edges()) {
    const auto& ev = mesh.edgeVertices(e);
    double angle = 0;
    for (TetId t : mesh.edgeFan(e)) angle += dihedralAngle(map, t, ev[0], ev[1]);
    const double turns = angle / kQuarter;
    s.angleQuarterTurns[e] = turns;
    const bool boundary = mesh.isBoundary(e);
    const long index = std::lround(turns) - (boundary ? 2 : 4);
    s.index[e] = static_cast<std::int8_t>(std::clamp(index, -100L, 100L));
    if (index == 0) {
      // Regular interior edges must have trivial holonomy; singular ones are checked below.
      if (!boundary && !edgeHolonomy(map, transitions, e).rotation().isIdentity())
        s.holonomyMismatch.push_back(e);
      continue;
    }
    s.edges.push_back(e);
    const std::optional<Direction> dir = edgeDirection(map, e, mesh.edgeFan(e).front());
    if (!dir) {
      s.unaligned.push_back(e);
      continue;
    }
    if (!boundary) {
      // The holonomy is a rotation about the edge by the index in quarter turns (mod 4);
      // the sense depends on the fan orientation, so accept ±index.
      const Transition h = edgeHolonomy(map, transitions, e);
      const std::optional<int> q = h.rotation().quarterTurnsAbout(*dir);
      const int m = static_cast<int>(((index % 4) + 4) % 4);
      if (!q || (*q != m && *q != (4 - m) % 4)) s.holonomyMismatch.push_back(e);
    }
  }

  // Nodes: vertices where singular edges do not continue as a single chain.
  core::IdVector<VertexId, std::vector<EdgeId>> incident(mesh.numVertices());
  for (EdgeId e : s.edges)
    for (VertexId v : mesh.edgeVertices(e)) incident[v].push_back(e);
  auto kind = [&](EdgeId e) { return std::pair(s.index[e], mesh.isBoundary(e)); };
  for (VertexId v : mesh.vertices()) {
    const auto& inc = incident[v];
    if (inc.empty()) continue;
    if (inc.size() != 2 || kind(inc[0]) != kind(inc[1])) {
      s.isNode[v] = 1;
      s.nodes.push_back(v);
    }
  }

  // Curves: walk from nodes, then close the remaining loops.
  core::IdVector<EdgeId, std::uint32_t> chainOf;
  for (EdgeChain& chain : traceEdgeChains(mesh, s.edges, incident, s.isNode, chainOf)) {
    SingularCurve c;
    c.index = s.index[chain.edges.front()];
    c.boundary = mesh.isBoundary(chain.edges.front());
    c.closed = chain.closed;
    c.edges = std::move(chain.edges);
    c.vertices = std::move(chain.vertices);
    const SingularCurveId id = s.curves.push_back(std::move(c));
    for (EdgeId e : s.curves[id].edges) s.curveOfEdge[e] = id;
  }
  return s;
}

}  // namespace flexhex::analysis
