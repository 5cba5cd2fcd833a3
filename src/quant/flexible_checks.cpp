#include "flexhex/quant/flexible_checks.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "flexhex/quant/arc_path.hpp"

namespace flexhex::quant {
namespace {

void finish(StructureViolation& v, const tmesh::TMesh& tm, const IntegerGridGraph& g,
            const BundleSearch& search, const std::vector<std::int32_t>& path) {
  v.arcPath = arcPathOfSearchPath(tm, g, search, path);
  for (ArcId a : v.arcPath)
    if (g.q()[a.index()] == 0) v.zeroArcs.push_back(a);
  std::sort(v.zeroArcs.begin(), v.zeroArcs.end());
  v.zeroArcs.erase(std::unique(v.zeroArcs.begin(), v.zeroArcs.end()), v.zeroArcs.end());
}

int distanceToBounds(int index, int low, int high) {
  if (index < low) return low - index;
  if (index > high) return index - high;
  return 0;
}

bool isBoundaryElement(const tmesh::TMesh& tm, const IntegerGridGraph& g, ElementIndex e) {
  switch (g.kind(e)) {
    case ElementKind::kNode:
      return (tm.nodes[g.node(e)].flags & tmesh::kNodeBoundary) != 0;
    case ElementKind::kArc:
      return tm.arcs[g.arc(e)].onBoundary;
    case ElementKind::kPatch:
      return tm.patches[g.patch(e)].isBoundary();
  }
  return false;
}

}  // namespace

std::vector<StructureViolation> findIndexViolations(const tmesh::TMesh& tm,
                                                    const IntegerGridGraph& g, int low, int high) {
  std::vector<StructureViolation> out;
  std::set<std::pair<ElementIndex, long>> done;  // singular points already in an analysed cluster
  for (ArcId a : tm.arcs.ids()) {
    if (!tm.arcs[a].isSingular()) continue;
    const ElementIndex e = g.arcElement(a);
    const LocalBox& interior = g.interior(e);
    for (long t = interior.lo[0]; t <= interior.hi[0]; ++t) {
      if (t % 2 == 0 || done.contains({e, t})) continue;  // odd t: hex-edge midpoints
      // A point no link touches is a cluster of one: nothing merges there.
      bool linked = false;
      for (std::uint32_t i : g.incidencesOf(e)) {
        const Box3 p = g.incidence(i).placement.toBlock(LocalBox{1, {t, 0}, {t, 0}});
        for (const Link& l : g.links(i)) linked = linked || !intersect(p, l.overlap).isEmpty();
      }
      if (!linked) continue;

      BundleSearch search(g);
      search.addStart(e, LocalBox{1, {t, 0}, {t, 0}});
      std::vector<std::int32_t> members;  // states on singular arcs
      search.run(
          [](ElementIndex) { return true; },
          [&](std::int32_t si) {
            const SearchState& s = search.state(si);
            if (g.kind(s.element) == ElementKind::kArc && tm.arcs[g.arc(s.element)].isSingular()) {
              members.push_back(si);
            }
            return true;
          });
      int index = 0;
      for (std::int32_t m : members) {
        const SearchState& s = search.state(m);
        index += tm.arcs[g.arc(s.element)].singularIndex * static_cast<int>(s.box.count());
        for (long u = s.box.lo[0]; u <= s.box.hi[0]; ++u) done.insert({s.element, u});
      }
      const int delta = distanceToBounds(index, low, high);
      if (delta == 0) continue;

      // Prune the search tree to the members; chains are its paths between key vertices
      // (members and branch points).
      const std::size_t n = search.numStates();
      std::vector<std::uint8_t> keep(n, 0), member(n, 0);
      std::vector<int> children(n, 0);
      for (std::int32_t m : members) {
        member[static_cast<std::size_t>(m)] = 1;
        for (std::int32_t k = m; k >= 0 && !keep[static_cast<std::size_t>(k)];
             k = search.state(k).parent)
          keep[static_cast<std::size_t>(k)] = 1;
      }
      for (std::size_t k = 0; k < n; ++k)
        if (keep[k] && search.state(static_cast<std::int32_t>(k)).parent >= 0)
          ++children[static_cast<std::size_t>(search.state(static_cast<std::int32_t>(k)).parent)];
      auto isKey = [&](std::int32_t k) {
        return member[static_cast<std::size_t>(k)] || children[static_cast<std::size_t>(k)] != 1 ||
               search.state(k).parent < 0;
      };
      // Index sum of the subtree below each kept state.
      std::vector<int> below(n, 0);
      for (std::size_t k = n; k-- > 0;) {  // children have larger indices than parents
        if (!keep[k]) continue;
        const SearchState& s = search.state(static_cast<std::int32_t>(k));
        if (member[k])
          below[k] += tm.arcs[g.arc(s.element)].singularIndex * static_cast<int>(s.box.count());
        if (s.parent >= 0) below[static_cast<std::size_t>(s.parent)] += below[k];
      }
      for (std::size_t k = 0; k < n; ++k) {
        const auto ki = static_cast<std::int32_t>(k);
        if (!keep[k] || !isKey(ki) || search.state(ki).parent < 0) continue;
        // The chain from key state k up to the next key ancestor.
        std::vector<std::int32_t> chain{ki};
        std::int32_t up = search.state(ki).parent;
        while (!isKey(up)) {
          chain.push_back(up);
          up = search.state(up).parent;
        }
        chain.push_back(up);
        std::reverse(chain.begin(), chain.end());
        const int i1 = below[k], i2 = index - below[k];
        if (std::max(distanceToBounds(i1, low, high), distanceToBounds(i2, low, high)) >= delta)
          continue;
        StructureViolation v;
        v.kind = ConstraintKind::kSingularIndex;
        v.description = "singularity cluster of index " + std::to_string(index) + " (bounds " +
                        std::to_string(low) + " … " + std::to_string(high) + ") splits into " +
                        std::to_string(i1) + " and " + std::to_string(i2);
        finish(v, tm, g, search, chain);
        out.push_back(std::move(v));
      }
    }
  }
  return out;
}

std::vector<StructureViolation> findPaddingViolations(const tmesh::TMesh& tm,
                                                      const IntegerGridGraph& g) {
  std::vector<StructureViolation> out;
  std::vector<ElementIndex> starts;
  for (ArcId a : tm.arcs.ids()) {
    const tmesh::Arc& arc = tm.arcs[a];
    if (arc.isSingular() && !arc.onBoundary && !arc.isFeature()) starts.push_back(g.arcElement(a));
  }
  for (NodeId n : tm.nodes.ids()) {
    const std::uint8_t f = tm.nodes[n].flags;
    if ((f & tmesh::kNodeSingular) && !(f & tmesh::kNodeBoundary) && !(f & tmesh::kNodeFeature))
      starts.push_back(g.nodeElement(n));
  }
  for (ElementIndex start : starts) {
    if (g.interior(start).isEmpty()) continue;
    BundleSearch search(g);
    search.addStart(start, g.interior(start));
    std::vector<std::int32_t> hits;
    search.run([](ElementIndex) { return true; },
               [&](std::int32_t si) {
                 if (!isBoundaryElement(tm, g, search.state(si).element)) return true;
                 hits.push_back(si);
                 return false;
               });
    for (std::int32_t h : hits) {
      StructureViolation v;
      v.kind = ConstraintKind::kSeparation;
      v.description = "an interior singularity merges into the boundary (padding)";
      finish(v, tm, g, search, search.pathTo(h));
      out.push_back(std::move(v));
    }
  }
  return out;
}

}  // namespace flexhex::quant
