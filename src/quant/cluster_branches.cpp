#include "flexhex/quant/cluster_branches.hpp"

#include "flexhex/quant/detail/arc_path.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <queue>
#include <set>

namespace flexhex::quant {
namespace {

int distanceToBounds(int index, int low, int high) {
  if (index < low) return low - index;
  if (index > high) return index - high;
  return 0;
}

}  // namespace

std::vector<Constraint> clusterExtensions(const tmesh::TMesh& tm, int index,
                                          const std::vector<ArcId>& members, int low, int high) {
  const int delta = distanceToBounds(index, low, high);
  std::vector<Constraint> out;
  if (delta == 0) return out;
  const std::set<ArcId> inCluster(members.begin(), members.end());
  std::set<std::vector<std::uint32_t>> seen;  // supports already emitted
  for (const tmesh::Block& block : tm.blocks) {
    for (const tmesh::BlockArc& a : block.arcs) {
      if (!inCluster.contains(a.arc)) continue;
      for (const tmesh::BlockArc& b : block.arcs) {
        const int i = tm.arcs[b.arc].singularIndex;
        if (i == 0 || inCluster.contains(b.arc) || b.direction.axis() != a.direction.axis() ||
            distanceToBounds(index + i, low, high) >= delta)
          continue;
        // Both arcs as running +axis: lay B's ends onto A's through transverse arcs only.
        const bool same = a.direction == b.direction;
        const auto p = shortestArcPathInBlockAvoiding(tm, block, a.from, same ? b.from : b.to,
                                                      a.direction.axis());
        const auto q = shortestArcPathInBlockAvoiding(tm, block, a.to, same ? b.to : b.from,
                                                      a.direction.axis());
        if (!p || !q) continue;
        std::vector<ArcTerm> terms;
        for (ArcId x : *p) terms.push_back({x, 1});
        for (ArcId x : *q) terms.push_back({x, 1});
        Constraint c = makeConstraint(std::move(terms), ConstraintSense::kEqual, 0,
                                      ConstraintKind::kSingularIndex);
        for (ArcTerm& t : c.terms) t.coeff = 1;  // Σ q = 0: an arc on both paths counts once
        std::vector<std::uint32_t> key;
        for (const ArcTerm& t : c.terms) key.push_back(t.arc.index());
        if (!c.terms.empty() && seen.insert(key).second) out.push_back(std::move(c));
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const Constraint& x, const Constraint& y) {
    return std::lexicographical_compare(
        x.terms.begin(), x.terms.end(), y.terms.begin(), y.terms.end(),
        [](const ArcTerm& s, const ArcTerm& t) { return s.arc < t.arc; });
  });
  return out;
}

}  // namespace flexhex::quant
