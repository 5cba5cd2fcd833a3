#include "flexhex/analysis/singularities.hpp"

#include "flexhex/analysis/detail/edge_chains.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "flexhex/core/error.hpp"

namespace flexhex::analysis {
namespace {

using core::Direction;
using core::TetId;
using core::Vec3d;
using mesh::TetMesh;

/// Dihedral angle from the double mirror of the parameters (SeamlessMap::paramsD), or nullopt
/// when rounding could have moved a face normal by more than ~1e-6 rad; then the exact path
/// below decides. Profiling `info` at 10^5 tets (docs/results/scale.md) showed the exact
/// normals of every (edge, tet) pair taking a third of the whole analysis; on sane tets the
/// filter accepts and costs ~1% of that.
///
/// Error bound, with u = 2^-53 and M = the largest |coordinate| of the tet's 4 corners: each
/// mirrored corner is within 2uM of the exact one (mpq_get_d truncates: one ulp), so each
/// double edge vector is within 6uM of the exact one per coordinate and at most 2M(1 + u) in
/// size; a double cross product of two of them is then within 48uM² (inputs) + 16uM² (its own
/// roundings) per coordinate of the exact cross product of the exact edge vectors. Taking
/// 128uM² per coordinate, |error| ≤ √3·128uM² < 256uM². A normal of length ≥ 2^20 · 256uM²
/// = 2^-25·M² thus has relative error ≤ 2^-20 and direction error ≤ ~1e-6 rad, and the angle
/// between two such normals is within ~2e-6 rad (1.3e-6 quarter turns) of the exact one —
/// far inside the ±0.5 quarter turn that rounding an edge's angle sum to its index allows
/// (and the ±0.25 that tmesh's flat-joint test allows). M outside [1e-100, 1e100] (where M²
/// could leave the normal double range) always takes the exact path.
std::optional<double> filteredDihedral(const mesh::TetParamsD& p, int la, int lb, int lc, int ld) {
  double m = 0;
  for (const Vec3d& q : p)
    for (std::size_t i = 0; i < 3; ++i) m = std::max(m, std::abs(q[i]));
  if (!(m >= 1e-100 && m <= 1e100)) return std::nullopt;
  const double threshold = std::ldexp(m * m, -25);
  const Vec3d e = p[lb] - p[la];
  const Vec3d c = core::cross(e, Vec3d(p[lc] - p[la]));
  const Vec3d d = core::cross(e, Vec3d(p[ld] - p[la]));
  const double cc = core::dot(c, c), dd = core::dot(d, d);
  if (!(cc >= threshold * threshold && dd >= threshold * threshold)) return std::nullopt;
  const Vec3d cu = c * (1 / std::sqrt(cc)), du = d * (1 / std::sqrt(dd));
  const Vec3d x = core::cross(cu, du);
  return std::atan2(std::sqrt(core::dot(x, x)), core::dot(cu, du));
}

/// Dihedral angle of tet t at its edge (a, b), in t's chart.
double dihedralAngle(const mesh::SeamlessMap& map, TetId t, VertexId a, VertexId b) {
  const TetMesh& mesh = map.mesh;
  const int la = mesh.localCorner(t, a), lb = mesh.localCorner(t, b);
  int lc = -1, ld = -1;
  for (int i = 0; i < 4; ++i) {
    if (i == la || i == lb) continue;
    (lc < 0 ? lc : ld) = i;
  }
  if (map.paramsD.size() == map.params.size()) {
    if (const std::optional<double> fast = filteredDihedral(map.paramsD[t], la, lb, lc, ld))
      return *fast;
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

/// The rotation part of edgeHolonomy: all that the singularity checks need, without composing
/// exact translations (rational arithmetic) around every edge.
core::Rotation holonomyRotation(const mesh::SeamlessMap& map, const FaceTransitions& transitions,
                                EdgeId e) {
  const TetMesh& mesh = map.mesh;
  const auto fan = mesh.edgeFan(e);
  const auto faces = mesh.edgeFaces(e);
  core::Rotation total;
  for (std::size_t k = 0; k < fan.size(); ++k) {
    const core::FaceId f = faces[(k + 1) % fan.size()];
    const int lf = mesh.localFace(fan[k], f);
    total = total.then(transitions.rotationAcross(TetMesh::halfFace(fan[k], lf)));
  }
  return total;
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
    const core::HalfFaceId h = TetMesh::halfFace(fan[k], lf);
    if (!transitions.isIdentityAcross(h)) total = total.then(transitions.across(h));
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
      if (!boundary && !holonomyRotation(map, transitions, e).isIdentity())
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
      const std::optional<int> q = holonomyRotation(map, transitions, e).quarterTurnsAbout(*dir);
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
