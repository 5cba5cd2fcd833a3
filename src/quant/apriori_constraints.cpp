#include "flexhex/quant/apriori_constraints.hpp"

#include <cmath>

#include "flexhex/quant/detail/curve_polyline.hpp"

namespace flexhex::quant {
namespace {

/// The smallest chord/length ratio over k equal-length pieces of a polyline.
double worstChordRatio(const std::vector<core::Vec3d>& points, int k) {
  std::vector<double> cumulative{0};
  for (std::size_t i = 1; i < points.size(); ++i) {
    const core::Vec3d d = points[i] - points[i - 1];
    cumulative.push_back(cumulative.back() + std::sqrt(core::dot(d, d)));
  }
  const double total = cumulative.back();
  if (total <= 0) return 1;
  auto at = [&](double s) {
    std::size_t i = 0;
    while (i + 2 < cumulative.size() && cumulative[i + 1] < s) ++i;
    const double span = cumulative[i + 1] - cumulative[i];
    const double u = span > 0 ? (s - cumulative[i]) / span : 0;
    return points[i] + (points[i + 1] - points[i]) * u;
  };
  double worst = 1;
  for (int j = 0; j < k; ++j) {
    const core::Vec3d d = at(total * (j + 1) / k) - at(total * j / k);
    worst = std::min(worst, std::sqrt(core::dot(d, d)) / (total / k));
  }
  return worst;
}

}  // namespace

std::vector<Constraint> consistencyConstraints(const tmesh::TMesh& tm) {
  std::vector<Constraint> out;
  for (const tmesh::Patch& p : tm.patches) {
    for (int pair = 0; pair < 2; ++pair) {
      std::vector<ArcTerm> terms;
      for (const tmesh::SideArc& sa : p.sides[pair]) terms.push_back({sa.arc, 1});
      for (const tmesh::SideArc& sa : p.sides[pair + 2]) terms.push_back({sa.arc, -1});
      Constraint c = makeConstraint(std::move(terms), ConstraintSense::kEqual, 0,
                                    ConstraintKind::kConsistency);
      if (!c.terms.empty()) out.push_back(std::move(c));
    }
  }
  return out;
}

std::vector<Constraint> curveLengthConstraints(const CriticalEntities& entities) {
  std::vector<Constraint> out;
  for (const CriticalEntity& e : entities.entities)
    if (e.isCurve() && !e.arcs.empty())
      out.push_back(atLeastOne(e.arcs, ConstraintKind::kCurveLength));
  return out;
}

std::vector<Constraint> curvedCurveConstraints(const mesh::TetMesh& mesh, const tmesh::TMesh& tm,
                                               const CriticalEntities& entities) {
  constexpr int kMaxPieces = 8;
  std::vector<Constraint> out;
  for (const CriticalEntity& e : entities.entities) {
    if (!e.isCurve() || e.arcs.empty()) continue;
    const auto chain = walkCurvePolyline(mesh, tm, e.arcs);
    if (!chain) continue;
    int k = 1;
    while (k < kMaxPieces && worstChordRatio(chain->points, k) < kMinChordRatio) ++k;
    if (k < 2) continue;
    std::vector<ArcTerm> terms;
    for (ArcId a : e.arcs) terms.push_back({a, 1});
    out.push_back(makeConstraint(std::move(terms), ConstraintSense::kGreaterEqual, k,
                                 ConstraintKind::kCurveLength));
  }
  return out;
}

std::vector<Constraint> selfAdjacencyConstraints(const tmesh::TMesh& tm) {
  std::vector<Constraint> out;
  for (const tmesh::Patch& p : tm.patches) {
    if (p.isBoundary() || p.blocks[0] != p.blocks[1]) continue;
    const tmesh::Block& block = tm.blocks[p.blocks[0]];
    const int axis = core::axisIndex(block.patches[p.blockPatch[0]].side.axis());
    std::vector<ArcTerm> terms;
    for (std::uint32_t k : block.boxEdges[4 * axis]) terms.push_back({block.arcs[k].arc, 1});
    out.push_back(makeConstraint(std::move(terms), ConstraintSense::kGreaterEqual, 3,
                                 ConstraintKind::kSelfAdjacency));
  }
  return out;
}

}  // namespace flexhex::quant
