// Wall fronts with the motorcycle rule (see wall_tracer.hpp).
#include "wall_tracer.hpp"

#include <cmath>
#include <string>

#include "flexhex/core/error.hpp"

namespace flexhex::trace::detail {

namespace {

/// The corners of tet `t` other than a and b.
std::array<Index, 2> otherCorners(const std::array<Index, 4>& v, Index a, Index b) {
  std::array<Index, 2> out{kNone, kNone};
  int n = 0;
  for (Index x : v)
    if (x != a && x != b && n < 2) out[static_cast<std::size_t>(n++)] = x;
  return out;
}

bool hasCorner(const std::array<Index, 4>& v, Index x) {
  return v[0] == x || v[1] == x || v[2] == x || v[3] == x;
}

/// The only non-zero coordinate of e, or −1.
int alignedAxis(const Vec3Q& e) {
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (sgn(e[i]) == 0) continue;
    if (axis >= 0) return -1;
    axis = i;
  }
  return axis;
}

double length(const Vec3d& v) {
  return std::sqrt(core::dot(v, v));
}

}  // namespace

void WallTracer::push(Index a, Index b, Index chart, int axis, double distance) {
  queue_.push(Front{distance, sequence_++, a, b, chart, axis});
}

bool WallTracer::placeWall(Index a, Index b, Index z, Index chart, int axis, double distance,
                           bool pushAllEdges) {
  FaceAttr& attr = mesh_.faceAttrOrInsert(a, b, z);
  if (attr.wall) return false;
  attr.wall = true;
  attr.distance = distance;
  push(a, z, chart, axis, distance);
  push(b, z, chart, axis, distance);
  if (pushAllEdges) push(a, b, chart, axis, distance);
  return true;
}

bool WallTracer::walkFan(Index a, Index b, Index t0, std::vector<FanTet>& fan) {
  std::vector<Index>& around = around_;
  mesh_.tetsWithEdge(a, b, around);
  fan.clear();
  Index cur = t0;
  auto [x, y] = otherCorners(mesh_.tetVertices(t0), a, b);
  core::Rotation startToCur;  // maps the start chart to cur's chart
  for (std::size_t step = 0; step <= around.size(); ++step) {
    fan.push_back({cur, x, y, startToCur.inverse()});
    Index next = kNone;
    for (Index t : around) {
      if (t != cur && hasCorner(mesh_.tetVertices(t), y)) {
        next = t;
        break;
      }
    }
    if (next == kNone) return false;  // boundary edge
    startToCur = startToCur.then(mesh_.rotation(mesh_.chart(cur), mesh_.chart(next)));
    if (next == t0) return startToCur.isIdentity();
    const auto o = otherCorners(mesh_.tetVertices(next), a, b);
    x = y;
    y = o[0] == x ? o[1] : o[0];
    cur = next;
  }
  return false;
}

void WallTracer::processFront(const Front& front) {
  pieces_.clear();
  mesh_.subEdges(front.a, front.b, pieces_);
  // processEdge does not touch pieces_, so iterating it is safe.
  for (const auto& p : pieces_) processEdge(front, p[0], p[1]);
}

void WallTracer::processEdge(const Front& front, Index a, Index b) {
  if (mesh_.edgeFlags(a, b) & kEdgeBlocking) {
    ++counts_.stopped;
    return;
  }
  mesh_.tetsWithEdge(a, b, scratch_);
  Index t0 = kNone;
  for (Index t : scratch_) {
    if (mesh_.chart(t) == front.chart) {
      t0 = t;
      break;
    }
  }
  core::require(t0 != kNone, "trace: a front's chart does not reach its edge");
  std::vector<FanTet>& fan = fan_;
  if (!walkFan(a, b, t0, fan)) {  // boundary (or singular) edge: walls end here
    ++counts_.stopped;
    return;
  }
  const int k = front.axis;
  const Vec3Q e = mesh_.param(t0, b) - mesh_.param(t0, a);
  core::require(sgn(e[k]) == 0, "trace: a front's edge does not lie in its plane");
  const int i1 = (k + 1) % 3, i2 = (k + 2) % 3;
  // Which side of the edge's line, within the plane, a vector points to.
  const auto side = [&](const Vec3Q& v) {
    const Rational c = e[i1] * v[i2] - e[i2] * v[i1];
    return sgn(c) > 0 ? 0 : 1;
  };
  const int d = alignedAxis(e);
  const int j = d >= 0 ? 3 - k - d : -1;  // normal of the other axis plane through the edge

  struct Candidate {
    bool valid = false, split = false;
    std::size_t fanIndex = 0;
    Index x = kNone, y = kNone;
    Rational lambda;
    Vec3Q v;  ///< the new wall face's third corner − a, in the start chart
  };
  bool wallOnSide[2] = {false, false};
  bool crossWall[2] = {false, false};  // walls of the other plane through e, on ±k
  Candidate candidate[2];
  for (std::size_t i = 0; i < fan.size(); ++i) {
    const FanTet& f = fan[i];
    const Vec3Q& pa = mesh_.param(f.tet, a);
    const Vec3Q vx = f.toStart.apply(Vec3Q(mesh_.param(f.tet, f.x) - pa));
    const Vec3Q vy = f.toStart.apply(Vec3Q(mesh_.param(f.tet, f.y) - pa));
    const int sx = sgn(vx[k]), sy = sgn(vy[k]);
    if (sy == 0) {  // face (a, b, y) lies in the plane
      const int s = side(vy);
      if (mesh_.isWall(a, b, f.y)) {
        wallOnSide[s] = true;
      } else {
        candidate[s] = Candidate{true, false, i, kNone, f.y, Rational(0), vy};
      }
    } else if (j >= 0 && sgn(vy[j]) == 0 && mesh_.isWall(a, b, f.y)) {
      crossWall[sy > 0 ? 0 : 1] = true;
    }
    if (sx * sy < 0) {  // the plane passes through the tet
      Rational lambda = vx[k] / (vx[k] - vy[k]);
      Vec3Q vm = vx + (vy - vx) * lambda;
      const int s = side(vm);
      candidate[s] = Candidate{true, true, i, f.x, f.y, std::move(lambda), std::move(vm)};
    }
  }
  if (crossWall[0] && crossWall[1] &&
      !crossWalls_) {  // the motorcycle rule: a wall passes through e
    ++counts_.stopped;
    return;
  }
  if (wallOnSide[0] == wallOnSide[1]) return;  // merged with a coplanar wall, or no sheet here
  Candidate& c = candidate[wallOnSide[0] ? 1 : 0];
  core::require(c.valid, "trace: a regular edge with its plane on one side only");
  const FanTet& f = fan[c.fanIndex];
  const Index z = c.split ? mesh_.splitEdge(c.x, c.y, c.lambda) : c.y;
  const Vec3d ed = core::toDouble(e), vz = core::toDouble(c.v);
  const double distance = front.distance + length(vz * (1.0 / 3) - ed * (1.0 / 6));
  const core::Direction normal =
      f.toStart.inverse().apply(core::Direction(core::axisFromIndex(k), true));
  placeWall(a, b, z, mesh_.chart(f.tet), core::axisIndex(normal.axis()), distance, false);
}

void WallTracer::seedEdge(Index a0, Index b0) {
  std::vector<std::array<Index, 2>> pieces;
  mesh_.subEdges(a0, b0, pieces);
  for (const auto& piece : pieces) {
    const Index p = piece[0], q = piece[1];
    bool changed = true;
    while (changed) {
      changed = false;
      mesh_.tetsWithEdge(p, q, scratch_);
      const std::vector<Index> tets = scratch_;
      for (Index t : tets) {
        const Vec3Q& pp = mesh_.param(t, p);
        const int d = alignedAxis(mesh_.param(t, q) - pp);
        if (d < 0) {
          throw core::Error(core::ErrorCode::kNotAligned,
                            "trace: singular or feature edge (" + std::to_string(p) + ", " +
                                std::to_string(q) + ") is not axis-aligned in tet " +
                                std::to_string(t));
        }
        const auto [x, y] = otherCorners(mesh_.tetVertices(t), p, q);
        for (int k = 0; k < 3 && !changed; ++k) {
          if (k == d) continue;
          const Rational& c = pp[k];
          const Rational px = mesh_.param(t, x)[k];
          const Rational py = mesh_.param(t, y)[k];
          const int sx = sgn(px - c), sy = sgn(py - c);
          if (sx == 0 && placeWall(p, q, x, mesh_.chart(t), k, 0, true)) ++counts_.seedFaces;
          if (sy == 0 && placeWall(p, q, y, mesh_.chart(t), k, 0, true)) ++counts_.seedFaces;
          if (sx * sy < 0) {
            const Index chart = mesh_.chart(t);
            const Index m = mesh_.splitEdge(x, y, Rational((c - px) / (py - px)));
            if (placeWall(p, q, m, chart, k, 0, true)) ++counts_.seedFaces;
            changed = true;
          }
        }
        if (changed) break;
      }
    }
  }
}

void WallTracer::seedVertex(Index v) {
  bool changed = true;
  while (changed) {
    changed = false;
    const std::vector<Index> tets = mesh_.tetsAt(v);
    for (Index t : tets) {
      const auto& tv = mesh_.tetVertices(t);
      for (int k = 0; k < 3 && !changed; ++k) {
        const Rational c = mesh_.param(t, v)[k];
        for (int i = 0; i < 4 && !changed; ++i) {
          for (int i2 = i + 1; i2 < 4 && !changed; ++i2) {
            if (tv[i] == v || tv[i2] == v) continue;
            const Rational px = mesh_.params(t)[i][k];
            const Rational py = mesh_.params(t)[i2][k];
            if (sgn(px - c) * sgn(py - c) < 0) {
              mesh_.splitEdge(tv[i], tv[i2], Rational((c - px) / (py - px)));
              changed = true;
            }
          }
        }
      }
      if (changed) break;
    }
  }
  for (Index t : std::vector<Index>(mesh_.tetsAt(v))) {
    const auto& tv = mesh_.tetVertices(t);
    for (int i = 0; i < 4; ++i) {
      for (int i2 = i + 1; i2 < 4; ++i2) {
        if (tv[i] == v || tv[i2] == v) continue;
        for (int k = 0; k < 3; ++k) {
          const Rational c = mesh_.param(t, v)[k];
          if (mesh_.params(t)[i][k] == c && mesh_.params(t)[i2][k] == c &&
              placeWall(v, tv[i], tv[i2], mesh_.chart(t), k, 0, true)) {
            ++counts_.seedFaces;
          }
        }
      }
    }
  }
}

void WallTracer::seedCut(Index t0, int axis, const Rational& value) {
  // Split every piece of t0 the plane crosses until the plane is a union of faces; pieces
  // can be split further by splits of their neighbours, so dead pieces pass to their children.
  std::vector<Index> work{t0};
  while (!work.empty()) {
    const Index t = work.back();
    work.pop_back();
    if (!mesh_.alive(t)) {
      for (Index c : mesh_.children(t)) work.push_back(c);
      continue;
    }
    const auto tv = mesh_.tetVertices(t);
    const mesh::TetParams tp = mesh_.params(t);
    bool split = false;
    for (int i = 0; i < 4 && !split; ++i) {
      for (int i2 = i + 1; i2 < 4 && !split; ++i2) {
        const Rational& px = tp[i][axis];
        const Rational& py = tp[i2][axis];
        if (sgn(px - value) * sgn(py - value) >= 0) continue;
        mesh_.splitEdge(tv[i], tv[i2], Rational((value - px) / (py - px)));
        work.push_back(t);  // now dead: its children are handled next
        split = true;
      }
    }
    if (split) continue;
    std::array<Index, 3> on{};
    int n = 0;
    for (int i = 0; i < 4; ++i)
      if (tp[i][axis] == value && n < 3) on[static_cast<std::size_t>(n++)] = tv[i];
    if (n == 3 && placeWall(on[0], on[1], on[2], mesh_.chart(t), axis, 0, true)) {
      ++counts_.seedFaces;
    }
  }
}

bool WallTracer::propagate(std::size_t maxLiveTets) {
  while (!queue_.empty()) {
    const Front front = queue_.top();
    queue_.pop();
    ++counts_.popped;
    processFront(front);
    if (mesh_.numLiveTets() > maxLiveTets) return false;
  }
  return true;
}

}  // namespace flexhex::trace::detail
