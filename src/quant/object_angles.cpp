#include "flexhex/quant/object_angles.hpp"

#include <cmath>
#include <numbers>

namespace flexhex::quant {
namespace {

using core::Vec3d;

double norm(const Vec3d& v) {
  return std::sqrt(core::dot(v, v));
}

/// Solid angle of tet t at its corner vertex v (van Oosterom–Strackee).
double cornerSolidAngle(const mesh::TetMesh& mesh, core::TetId t, core::VertexId v) {
  const auto& tv = mesh.tetVertices(t);
  Vec3d e[3];
  int k = 0;
  for (core::VertexId w : tv)
    if (w != v) e[k++] = mesh.position(w) - mesh.position(v);
  const double la = norm(e[0]), lb = norm(e[1]), lc = norm(e[2]);
  const double num = std::abs(core::tripleProduct(e[0], e[1], e[2]));
  const double den = la * lb * lc + core::dot(e[0], e[1]) * lc + core::dot(e[0], e[2]) * lb +
                     core::dot(e[1], e[2]) * la;
  double omega = 2 * std::atan2(num, den);
  if (omega < 0) omega += 2 * std::numbers::pi;
  return omega;
}

/// Object-space dihedral angle of tet t at its edge (a, b).
double objectDihedral(const mesh::TetMesh& mesh, core::TetId t, core::VertexId a,
                      core::VertexId b) {
  int c = -1, d = -1;
  for (core::VertexId w : mesh.tetVertices(t)) {
    if (w == a || w == b) continue;
    (c < 0 ? c : d) = static_cast<int>(w.index());
  }
  Vec3d e = mesh.position(b) - mesh.position(a);
  e *= 1.0 / norm(e);
  Vec3d u = mesh.position(core::VertexId(static_cast<std::uint32_t>(c))) - mesh.position(a);
  Vec3d w = mesh.position(core::VertexId(static_cast<std::uint32_t>(d))) - mesh.position(a);
  u -= e * core::dot(u, e);
  w -= e * core::dot(w, e);
  return std::atan2(norm(core::cross(u, w)), core::dot(u, w));
}

/// Whether all faces of a patch lie in one plane (normals within kFlatPatchAngle of the
/// first face's, and every vertex on that face's plane up to the same angle at its distance).
bool isFlat(const mesh::TetMesh& mesh, const tmesh::Patch& p) {
  if (p.faces.empty()) return false;
  auto normalOf = [&](core::FaceId f) {
    const auto& v = mesh.faceVertices(f);
    Vec3d n = core::cross(mesh.position(v[1]) - mesh.position(v[0]),
                          mesh.position(v[2]) - mesh.position(v[0]));
    const double l = norm(n);
    return l > 0 ? n * (1.0 / l) : n;
  };
  const Vec3d n0 = normalOf(p.faces.front());
  const Vec3d x0 = mesh.position(mesh.faceVertices(p.faces.front())[0]);
  const double sinTol = std::sin(kFlatPatchAngle);
  for (core::FaceId f : p.faces) {
    if (norm(core::cross(normalOf(f), n0)) > sinTol) return false;
    for (core::VertexId v : mesh.faceVertices(f)) {
      const Vec3d d = mesh.position(v) - x0;
      if (std::abs(core::dot(d, n0)) > sinTol * norm(d)) return false;
    }
  }
  return true;
}

}  // namespace

ObjectAngles computeObjectAngles(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                                 bool refinable) {
  const mesh::TetMesh& mesh = map.mesh;
  ObjectAngles out;
  // A smooth boundary point, as the fine hexes of a refined layout see it: the tangent plane.
  // The tessellation's own solid angle there is slightly below 2π on convex surface, which
  // would let a single hex corner sit on the sphere (s17u's one-hex layout: flat fine hexes).
  auto smoothed = [&](double omega) {
    constexpr double kTwoPi = 2 * std::numbers::pi;
    return refinable && std::abs(omega - kTwoPi) < 2 * kCreaseAngle ? kTwoPi : omega;
  };
  for (const tmesh::Node& n : tm.nodes) {
    double omega = 0;
    for (core::TetId t : mesh.vertexTets(n.vertex)) omega += cornerSolidAngle(mesh, t, n.vertex);
    out.node.push_back((n.flags & tmesh::kNodeBoundary) ? smoothed(omega) : omega);
  }
  for (const tmesh::Arc& a : tm.arcs) {
    const core::EdgeId e = a.edges.front();
    const auto& ev = mesh.edgeVertices(e);
    double angle = 0;
    for (core::TetId t : mesh.edgeFan(e)) angle += objectDihedral(mesh, t, ev[0], ev[1]);
    out.arc.push_back(a.onBoundary ? smoothed(2 * angle) : 2 * angle);
  }
  for (const tmesh::Patch& p : tm.patches) {
    out.patch.push_back(p.isBoundary() ? 2 * std::numbers::pi : 4 * std::numbers::pi);
    out.patchEdge.push_back(!p.isBoundary()                ? 2 * std::numbers::pi
                            : refinable || isFlat(mesh, p) ? std::numbers::pi
                                                           : 0.0);
  }
  for (core::ArcId id : tm.arcs.ids()) {
    const tmesh::Arc& a = tm.arcs[id];
    double demand = 2 * std::numbers::pi;
    if (a.onBoundary) {
      const double dihedral = out.arc[id] / 2;  // (smoothed to π if refinable and not a crease)
      if (std::abs(dihedral - std::numbers::pi) >= kCreaseAngle) {
        demand = dihedral;
      } else {
        demand = std::numbers::pi;
        for (core::PatchId p : a.patches)
          if (tm.patches[p].isBoundary() && out.patchEdge[p] == 0) demand = 0;
      }
    }
    out.arcEdge.push_back(demand);
  }
  return out;
}

int minimumHexesAroundEdge(double dihedral) {
  return static_cast<int>(std::floor((dihedral + kCreaseAngle) / std::numbers::pi)) + 1;
}

int minimumHexCorners(double solidAngle) {
  // A corner spanning (numerically) the full 2π is degenerate, so Ω = 2π needs two corners.
  constexpr double kTolerance = 1e-6;
  return static_cast<int>(std::floor((solidAngle + kTolerance) / (2 * std::numbers::pi))) + 1;
}

}  // namespace flexhex::quant
