#include "flexhex/quant/feature_corner_rule.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "check_support.hpp"
#include "flexhex/quant/detail/curve_polyline.hpp"

namespace flexhex::quant {
namespace {

using core::FeatureCurveId;
using core::Vec3d;

/// A grid point as (element, local coordinates).
struct GridPoint {
  ElementIndex element = 0;
  LocalBox box;
};

/// A merged point (one hex vertex or hex-edge midpoint): its search, and per feature curve
/// the mean position of its points on that curve.
struct Merged {
  std::unique_ptr<BundleSearch> search;
  std::map<std::uint32_t, std::pair<Vec3d, int>> onCurve;  // curve → (sum, count)
  [[nodiscard]] std::optional<Vec3d> position(FeatureCurveId c) const {
    const auto it = onCurve.find(c.index());
    if (it == onCurve.end()) return std::nullopt;
    return it->second.first * (1.0 / it->second.second);
  }
};

/// A feature curve's polyline in chain order (arcs joined end to end), for tangents.
class CurvePolyline {
 public:
  CurvePolyline(const mesh::SeamlessMap& map, const tmesh::TMesh& tm, FeatureCurveId c) {
    std::vector<ArcId> arcs;
    for (ArcId a : tm.arcs.ids())
      if (tm.arcs[a].featureCurve == c) arcs.push_back(a);
    if (arcs.empty()) return;
    std::optional<CurvePolylinePoints> chain = walkCurvePolyline(map.mesh, tm, arcs);
    if (!chain) return;  // a branching curve: no chain, no tangents
    closed_ = chain->closed;
    points_ = std::move(chain->points);
    cumulative_.push_back(0);
    for (std::size_t i = 1; i < points_.size(); ++i) {
      const Vec3d d = points_[i] - points_[i - 1];
      cumulative_.push_back(cumulative_.back() + std::sqrt(core::dot(d, d)));
    }
  }

  [[nodiscard]] bool valid() const { return points_.size() >= 2 && cumulative_.back() > 0; }

  /// The angle at x between the curve's tangent rays towards y₁ and y₂ (all on the curve),
  /// each measured over kTangentFraction of the way along the curve.
  [[nodiscard]] double tangentAngle(const Vec3d& x, const Vec3d& y1, const Vec3d& y2) const {
    const double s = project(x);
    const Vec3d t1 = at(s + kTangentFraction * towards(s, project(y1))) - at(s);
    const Vec3d t2 = at(s + kTangentFraction * towards(s, project(y2))) - at(s);
    const double l = std::sqrt(core::dot(t1, t1) * core::dot(t2, t2));
    if (l <= 0) return 0;
    return std::acos(std::clamp(core::dot(t1, t2) / l, -1.0, 1.0));
  }

 private:
  [[nodiscard]] double total() const { return cumulative_.back(); }
  /// Arc length from s to s2 along the curve (the shorter way round on a closed curve).
  [[nodiscard]] double towards(double s, double s2) const {
    double d = s2 - s;
    if (closed_) {
      if (d > total() / 2) d -= total();
      if (d < -total() / 2) d += total();
    }
    return d;
  }
  [[nodiscard]] Vec3d at(double s) const {
    if (closed_) {
      s = std::fmod(s, total());
      if (s < 0) s += total();
    }
    s = std::clamp(s, 0.0, total());
    std::size_t i = 0;
    while (i + 2 < cumulative_.size() && cumulative_[i + 1] < s) ++i;
    const double span = cumulative_[i + 1] - cumulative_[i];
    const double u = span > 0 ? (s - cumulative_[i]) / span : 0;
    return points_[i] + (points_[i + 1] - points_[i]) * u;
  }
  /// Arc length of the polyline point nearest to x.
  [[nodiscard]] double project(const Vec3d& x) const {
    double best = 1e300, bestS = 0;
    for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
      const Vec3d d = points_[i + 1] - points_[i];
      const double dd = core::dot(d, d);
      const double u = dd > 0 ? std::clamp(core::dot(x - points_[i], d) / dd, 0.0, 1.0) : 0;
      const Vec3d r = points_[i] + d * u - x;
      if (core::dot(r, r) < best) {
        best = core::dot(r, r);
        bestS = cumulative_[i] + u * (cumulative_[i + 1] - cumulative_[i]);
      }
    }
    return bestS;
  }

  std::vector<Vec3d> points_;
  std::vector<double> cumulative_;
  bool closed_ = false;
};

class Rule {
 public:
  Rule(const mesh::SeamlessMap& map, const tmesh::TMesh& tm, const IntegerGridGraph& g,
       bool refinable)
      : map_(map), tm_(tm), g_(g), refinable_(refinable) {}

  std::vector<StructureViolation> run() {
    for (std::uint32_t i = 0; i < g_.numIncidences(); ++i) {
      const Incidence& inc = g_.incidence(i);
      for (const Link& l : g_.links(i)) {
        const LocalBox box = inc.placement.toLocal(l.overlap);
        if (box.dim == 0) {
          analyseVertex({inc.element, box});
          continue;
        }
        auto roundUp = [](long x) { return x + (x % 2); };  // local coordinates are ≥ 0
        const long t0 = box.dim == 2 ? roundUp(box.lo[1]) : 0, t1 = box.dim == 2 ? box.hi[1] : 0;
        for (long t = t0; t <= t1; t += 2)
          for (long s = roundUp(box.lo[0]); s <= box.hi[0]; s += 2)
            analyseVertex({inc.element, LocalBox{box.dim, {s, t}, {s, t}}});
      }
    }
    return std::move(out_);
  }

 private:
  using Key = std::pair<ElementIndex, std::array<long, 2>>;

  /// Curves an element lies on: an arc's own, a node's through its arcs.
  void curvesOf(ElementIndex e, std::vector<FeatureCurveId>& out) const {
    out.clear();
    if (g_.kind(e) == ElementKind::kArc) {
      const tmesh::Arc& a = tm_.arcs[g_.arc(e)];
      if (a.isFeature()) out.push_back(a.featureCurve);
    } else if (g_.kind(e) == ElementKind::kNode) {
      for (ArcId a : tm_.nodes[g_.node(e)].arcs)
        if (tm_.arcs[a].isFeature()) out.push_back(tm_.arcs[a].featureCurve);
    }
  }

  /// Object position of a grid point on a node or an arc (by polyline length: on a straight
  /// stretch any points are collinear, which is all the rule asks).
  Vec3d positionOf(const GridPoint& p) const {
    if (g_.kind(p.element) == ElementKind::kNode)
      return map_.mesh.position(tm_.nodes[g_.node(p.element)].vertex);
    const ArcId a = g_.arc(p.element);
    const tmesh::Arc& arc = tm_.arcs[a];
    const double f =
        static_cast<double>(p.box.lo[0]) / static_cast<double>(g_.resolution() * g_.q()[a]);
    std::vector<double> cumulative{0};
    for (std::size_t k = 0; k + 1 < arc.vertices.size(); ++k) {
      const Vec3d d = map_.mesh.position(arc.vertices[k + 1]) - map_.mesh.position(arc.vertices[k]);
      cumulative.push_back(cumulative.back() + std::sqrt(core::dot(d, d)));
    }
    const double target = f * cumulative.back();
    std::size_t k = 0;
    while (k + 2 < cumulative.size() && cumulative[k + 1] < target) ++k;
    const double span = cumulative[k + 1] - cumulative[k];
    const double u = span > 0 ? (target - cumulative[k]) / span : 0;
    const Vec3d x0 = map_.mesh.position(arc.vertices[k]),
                x1 = map_.mesh.position(arc.vertices[k + 1]);
    return x0 + (x1 - x0) * u;
  }

  const Merged& merged(const GridPoint& p) {
    const Key key{p.element, p.box.lo};
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    Merged m;
    m.search = std::make_unique<BundleSearch>(g_);
    m.search->addStart(p.element, p.box);
    m.search->run([](ElementIndex) { return true; }, [](std::int32_t) { return true; });
    std::vector<FeatureCurveId> curves;
    for (std::size_t k = 0; k < m.search->numStates(); ++k) {
      const SearchState& s = m.search->state(static_cast<std::int32_t>(k));
      curvesOf(s.element, curves);
      if (curves.empty()) continue;
      const Vec3d x = positionOf({s.element, s.box});
      for (FeatureCurveId c : curves) {
        auto& [sum, count] = m.onCurve[c.index()];
        sum += x;
        ++count;
      }
    }
    return cache_.emplace(key, std::move(m)).first->second;
  }

  /// The element whose interior holds block point x of block b, with its local coordinates.
  std::optional<GridPoint> pointAt(BlockId b, const Vec3i& x) const {
    const tmesh::Block& block = tm_.blocks[b];
    auto test = [&](std::uint32_t inc) -> std::optional<GridPoint> {
      const Incidence& i = g_.incidence(inc);
      const Box3 point{x, x};
      if (intersect(i.box, point).isEmpty()) return std::nullopt;
      return GridPoint{i.element, i.placement.toLocal(point)};
    };
    for (std::uint32_t k = 0; k < block.nodes.size(); ++k)
      if (auto p = test(g_.nodeIncidence(b, k))) return p;
    for (std::uint32_t k = 0; k < block.arcs.size(); ++k)
      if (auto p = test(g_.arcIncidence(b, k))) return p;
    for (std::uint32_t k = 0; k < block.patches.size(); ++k)
      if (auto p = test(g_.patchIncidence(b, k))) return p;
    return std::nullopt;  // a block-interior point: merges with nothing
  }

  /// The link path in m's search from its start to its nearest state on curve c.
  bool separate(const GridPoint& start, FeatureCurveId c, const std::string& what) {
    std::vector<FeatureCurveId> curves;
    curvesOf(start.element, curves);
    if (std::find(curves.begin(), curves.end(), c) != curves.end()) return false;  // its own
    const Merged& m = merged(start);
    for (std::size_t k = 1; k < m.search->numStates(); ++k) {
      const SearchState& s = m.search->state(static_cast<std::int32_t>(k));
      curvesOf(s.element, curves);
      if (std::find(curves.begin(), curves.end(), c) == curves.end()) continue;
      StructureViolation v;
      v.kind = ConstraintKind::kSingularIndex;
      v.description = what;
      detail::finishViolation(v, tm_, g_, *m.search,
                              m.search->pathTo(static_cast<std::int32_t>(k)));
      if (v.zeroArcs.empty()) return false;
      out_.push_back(std::move(v));
      return true;
    }
    return false;
  }

  void analyseVertex(const GridPoint& vertex) {
    if (!analysed_.insert({vertex.element, vertex.box.lo}).second) return;
    const Merged& mv = merged(vertex);
    if (mv.onCurve.empty()) return;
    for (std::size_t k = 0; k < mv.search->numStates(); ++k)
      analysed_.insert({mv.search->state(static_cast<std::int32_t>(k)).element,
                        mv.search->state(static_cast<std::int32_t>(k)).box.lo});
    for (const auto& [bi, pa] : detail::blockPositions(g_, *mv.search)) {
      const BlockId b(bi);
      const Vec3i p{pa[0], pa[1], pa[2]};
      const Vec3i e = blockExtent(tm_, b, g_.q()) * g_.resolution();
      if (e[0] == 0 || e[1] == 0 || e[2] == 0) continue;
      for (int a1 = 0; a1 < 3; ++a1)
        for (int a2 = a1 + 1; a2 < 3; ++a2)
          for (int s1 : {-1, 1})
            for (int s2 : {-1, 1}) checkCorner(mv, b, p, e, a1, s1, a2, s2);
    }
  }

  void checkCorner(const Merged& mv, BlockId b, const Vec3i& p, const Vec3i& e, int a1, int s1,
                   int a2, int s2) {
    Vec3i m1 = p, w1 = p, m2 = p, w2 = p;
    m1[a1] += s1;
    w1[a1] += 2 * s1;
    m2[a2] += s2;
    w2[a2] += 2 * s2;
    if (w1[a1] < 0 || w1[a1] > e[a1] || w2[a2] < 0 || w2[a2] > e[a2]) return;
    const auto pm1 = pointAt(b, m1), pm2 = pointAt(b, m2);
    const auto pw1 = pointAt(b, w1), pw2 = pointAt(b, w2);
    if (!pm1 || !pm2 || !pw1 || !pw2) return;
    const Merged &e1 = merged(*pm1), &e2 = merged(*pm2);
    for (const auto& [ci, unused] : mv.onCurve) {
      const FeatureCurveId c(ci);
      // Both edges along the curve; or, for a refinable layout, also edges across a face
      // whose far ends lie on the curve: placed on it, they are chords of the curve as well.
      const bool along = e1.position(c) && e2.position(c);
      if (!along && !refinable_) continue;
      const auto x1 = merged(*pw1).position(c), x2 = merged(*pw2).position(c);
      const auto xv = mv.position(c);
      if (!x1 || !x2 || !xv) continue;
      const Vec3d d1 = *x1 - *xv, d2 = *x2 - *xv;
      const double l = std::sqrt(core::dot(d1, d1) * core::dot(d2, d2));
      if (l <= 0) continue;
      double angle = std::acos(std::clamp(core::dot(d1, d2) / l, -1.0, 1.0));
      if (refinable_ && along) {
        const CurvePolyline& curve = polyline(c);
        if (curve.valid()) angle = curve.tangentAngle(*xv, *x1, *x2);
      }
      if (angle <= kMaxFeatureCornerAngle) continue;
      const std::string what = "a quad corner spans " +
                               std::to_string(angle * 180 / 3.14159265358979323846) +
                               "° along feature curve " + std::to_string(ci);
      // Separate whichever edge was merged onto the curve; else a far end that was; else the
      // vertex.
      bool any = separate(*pm1, c, what) | separate(*pm2, c, what);
      if (!any && !along) any = separate(*pw1, c, what) | separate(*pw2, c, what);
      if (!any) {
        if (const auto pv = pointAt(b, p)) separate(*pv, c, what);
      }
    }
  }

  const CurvePolyline& polyline(FeatureCurveId c) {
    auto it = polylines_.find(c.index());
    if (it == polylines_.end())
      it = polylines_.emplace(c.index(), CurvePolyline(map_, tm_, c)).first;
    return it->second;
  }

  const mesh::SeamlessMap& map_;
  const tmesh::TMesh& tm_;
  const IntegerGridGraph& g_;
  bool refinable_ = false;
  std::map<std::uint32_t, CurvePolyline> polylines_;
  std::map<Key, Merged> cache_;
  std::set<Key> analysed_;
  std::vector<StructureViolation> out_;
};

}  // namespace

std::vector<StructureViolation> findStraightFeatureCorners(const mesh::SeamlessMap& map,
                                                           const tmesh::TMesh& tm,
                                                           const IntegerGridGraph& graph,
                                                           bool refinable) {
  if (graph.resolution() != 2) return {};
  return Rule(map, tm, graph, refinable).run();
}

}  // namespace flexhex::quant
