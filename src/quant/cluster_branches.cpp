#include "flexhex/quant/cluster_branches.hpp"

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

/// The parametrically shortest path of block arcs between two node incidences that uses no
/// arc along `axis` (so both ends have the same `axis` coordinate); empty optional if none.
std::optional<std::vector<ArcId>> transversePath(const tmesh::TMesh& tm, const tmesh::Block& block,
                                                 core::Axis axis, std::uint32_t from,
                                                 std::uint32_t to) {
  const std::size_t n = block.nodes.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::int64_t> via(n, -1);
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  dist[from] = 0;
  queue.push({0, from});
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    if (u == to) break;
    for (std::uint32_t k = 0; k < block.arcs.size(); ++k) {
      const tmesh::BlockArc& ba = block.arcs[k];
      if (ba.direction.axis() == axis || (ba.from != u && ba.to != u)) continue;
      const std::uint32_t v = ba.from == u ? ba.to : ba.from;
      const double nd = d + tm.arcs[ba.arc].length.get_d();
      if (nd < dist[v]) {
        dist[v] = nd;
        via[v] = k;
        queue.push({nd, v});
      }
    }
  }
  if (from != to && via[to] < 0) return std::nullopt;
  std::vector<ArcId> path;
  for (std::uint32_t v = to; v != from;) {
    const tmesh::BlockArc& ba = block.arcs[static_cast<std::size_t>(via[v])];
    path.push_back(ba.arc);
    v = ba.from == v ? ba.to : ba.from;
  }
  return path;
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
        const auto p = transversePath(tm, block, a.direction.axis(), a.from, same ? b.from : b.to);
        const auto q = transversePath(tm, block, a.direction.axis(), a.to, same ? b.to : b.from);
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
