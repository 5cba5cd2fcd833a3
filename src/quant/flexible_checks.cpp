#include "flexhex/quant/flexible_checks.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "check_support.hpp"
#include "flexhex/tmesh/singular_curves.hpp"

namespace flexhex::quant {
namespace {

using detail::finishViolation;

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
  std::int32_t clusters = 0;                     // out-of-bounds clusters found so far
  for (ArcId a : tm.arcs.ids()) {
    if (!tm.arcs[a].isSingular()) continue;
    const ElementIndex e = g.arcElement(a);
    const LocalBox& interior = g.interior(e);
    for (long t = interior.lo[0]; t <= interior.hi[0]; ++t) {
      if (t % 2 == 0 || done.contains({e, t})) continue;  // odd t: hex-edge midpoints
      // A point no link touches is a cluster of one: nothing merges there, so its index is its
      // arc's. That may be out of bounds only if the input is (e.g. every convex edge with
      // bounds 0 … 2), and the paper lets such singularities stay as they are (§4.3.2: they
      // never get worse); the verifier judges them the same way.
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
      const std::int32_t cluster = clusters++;
      std::vector<ArcId> memberArcs;
      for (std::int32_t m : members) memberArcs.push_back(g.arc(search.state(m).element));
      std::sort(memberArcs.begin(), memberArcs.end());
      memberArcs.erase(std::unique(memberArcs.begin(), memberArcs.end()), memberArcs.end());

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
        v.cluster = cluster;
        v.clusterIndex = index;
        v.clusterArcs = memberArcs;
        v.description = "singularity cluster of index " + std::to_string(index) + " (bounds " +
                        std::to_string(low) + " … " + std::to_string(high) + ") splits into " +
                        std::to_string(i1) + " and " + std::to_string(i2);
        finishViolation(v, tm, g, search, chain);
        out.push_back(std::move(v));
      }
    }
  }
  return out;
}

std::vector<StructureViolation> findPaddingViolations(const tmesh::TMesh& tm,
                                                      const IntegerGridGraph& g) {
  std::vector<StructureViolation> out;
  const Quantization& q = g.q();
  std::vector<ElementIndex> starts;
  for (ArcId a : tm.arcs.ids())
    if (tmesh::isInteriorSingularArc(tm.arcs[a])) starts.push_back(g.arcElement(a));
  for (NodeId n : tm.nodes.ids()) {
    const std::uint8_t f = tm.nodes[n].flags;
    if ((f & tmesh::kNodeSingular) && !(f & tmesh::kNodeBoundary) && !(f & tmesh::kNodeFeature))
      starts.push_back(g.nodeElement(n));
  }
  // Whole curves: the nodes a curve passes through must stay inside too, except those its
  // zero arcs pull onto its own boundary end (the curve just gets shorter there); a curve
  // whose arcs all collapse onto a boundary end vanishes into the boundary.
  for (const tmesh::ArcCurve& c : tmesh::interiorSingularCurves(tm)) {
    const std::size_t m = c.arcs.size();
    std::vector<std::uint8_t> pulled(m + 1, 0);
    auto boundaryNode = [&](NodeId n) { return (tm.nodes[n].flags & tmesh::kNodeBoundary) != 0; };
    if (!c.closed) {
      if (boundaryNode(c.nodes.front()))
        for (std::size_t i = 0; i <= m && (i == 0 || q[c.arcs[i - 1]] == 0); ++i) pulled[i] = 1;
      if (boundaryNode(c.nodes.back()))
        for (std::size_t i = m + 1; i-- > 0 && (i == m || q[c.arcs[i]] == 0);) pulled[i] = 1;
    }
    bool allZero = true;
    for (ArcId a : c.arcs) allZero = allZero && q[a] == 0;
    if (allZero && !c.closed && (boundaryNode(c.nodes.front()) || boundaryNode(c.nodes.back()))) {
      StructureViolation v;
      v.kind = ConstraintKind::kSeparation;
      v.description = "an interior singular curve collapses onto the boundary (padding)";
      v.arcPath = c.arcs;
      v.zeroArcs = zeroArcsOn(v.arcPath, q);  // all of them
      out.push_back(std::move(v));
      continue;
    }
    for (std::size_t i = 1; i < m; ++i)
      if (!pulled[i] && !(tm.nodes[c.nodes[i]].flags & tmesh::kNodeBoundary))
        starts.push_back(g.nodeElement(c.nodes[i]));
  }
  std::sort(starts.begin(), starts.end());
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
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
      finishViolation(v, tm, g, search, search.pathTo(h));
      out.push_back(std::move(v));
    }
  }
  return out;
}

namespace {

/// Hex corners at a vertex point: octants of positive-volume blocks around its distinct block
/// positions.
int hexCornersAt(const tmesh::TMesh& tm, const IntegerGridGraph& g, const BundleSearch& search) {
  const detail::BlockPositions positions = detail::blockPositions(g, search);
  int corners = 0;
  for (const auto& [b, p] : positions) {
    const Vec3i e = blockExtent(tm, BlockId(b), g.q()) * g.resolution();
    int octants = 1;
    for (int axis = 0; axis < 3; ++axis) {
      if (e[axis] == 0)
        octants = 0;
      else if (p[axis] != 0 && p[axis] != e[axis])
        octants *= 2;
    }
    corners += octants;
  }
  return corners;
}

}  // namespace

std::vector<StructureViolation> findVertexViolations(const tmesh::TMesh& tm,
                                                     const IntegerGridGraph& g,
                                                     const ObjectAngles& angles) {
  std::vector<StructureViolation> out;
  detail::SettledPoints done;
  auto omegaOf = [&](ElementIndex el) { return detail::elementSolidAngle(g, angles, el); };
  auto analyse = [&](ElementIndex e, const LocalBox& point) {
    if (done.contains({e, point.lo}) || !detail::isLinked(g, e, point)) return;
    BundleSearch search(g);
    search.addStart(e, point);
    search.run([](ElementIndex) { return true; }, [](std::int32_t) { return true; });
    const auto [tightest, omegaMin] = detail::settleAndFindTightest(search, done, omegaOf);
    const int corners = hexCornersAt(tm, g, search);
    const int needed = minimumHexCorners(omegaMin);
    if (corners == 0 || corners >= needed) return;
    // Separate the most constrained point from the points of larger solid angle.
    detail::separateFromRoot(tm, g, search.state(tightest), omegaMin, omegaOf, 1e-6,
                             "a hex vertex keeps " + std::to_string(corners) +
                                 " hex corner(s) for solid angle " + std::to_string(omegaMin) +
                                 " (needs " + std::to_string(needed) + ")",
                             out);
  };
  // Only grid points that some link touches can merge: enumerate the vertex points (all
  // block coordinates even) of the link overlaps.
  const long R = g.resolution();
  for (std::uint32_t i = 0; i < g.numIncidences(); ++i) {
    const Incidence& inc = g.incidence(i);
    for (const Link& l : g.links(i)) {
      const LocalBox box = inc.placement.toLocal(l.overlap);
      if (box.dim == 0) {
        analyse(inc.element, box);
        continue;
      }
      auto roundUp = [R](long x) { return x + (R - x % R) % R; };  // local coordinates are ≥ 0
      const long s0 = roundUp(box.lo[0]), t0 = box.dim == 2 ? roundUp(box.lo[1]) : 0;
      for (long t = t0; t <= (box.dim == 2 ? box.hi[1] : 0); t += (box.dim == 2 ? R : 1))
        for (long s = s0; s <= box.hi[0]; s += R)
          analyse(inc.element, LocalBox{box.dim, {s, t}, {s, t}});
    }
  }
  return out;
}

std::vector<StructureViolation> findCollapsedSurfaces(const tmesh::TMesh& tm,
                                                      const CriticalEntities& ce,
                                                      const Quantization& q) {
  std::vector<StructureViolation> out;
  auto sideLength = [&](const tmesh::Patch& p, int side) {
    long total = 0;
    for (const tmesh::SideArc& sa : p.sides[side]) total += q[sa.arc];
    return total;
  };
  for (std::size_t i = 0; i < ce.entities.size(); ++i) {
    const CriticalEntity& e = ce.entities[i];
    if (e.kind != EntityKind::kFeatureSurface || e.patches.empty()) continue;
    bool hasArea = false;
    PatchId largest = e.patches.front();
    for (PatchId p : e.patches) {
      const tmesh::Patch& patch = tm.patches[p];
      hasArea = hasArea || (sideLength(patch, 0) > 0 && sideLength(patch, 1) > 0);
      const tmesh::Patch& best = tm.patches[largest];
      if (patch.width * patch.height > best.width * best.height) largest = p;
    }
    if (hasArea) continue;
    const tmesh::Patch& patch = tm.patches[largest];
    for (int side : {0, 1}) {
      if (sideLength(patch, side) > 0) continue;
      StructureViolation v;
      v.kind = ConstraintKind::kCurveLength;
      v.entityA = v.entityB = static_cast<std::int32_t>(i);
      v.description = "feature surface " + std::to_string(i) + " collapsed (no patch with area)";
      for (const tmesh::SideArc& sa : patch.sides[side]) v.arcPath.push_back(sa.arc);
      v.zeroArcs = zeroArcsOn(v.arcPath, q);  // all of them: the side has length 0
      out.push_back(std::move(v));
    }
  }
  return out;
}

}  // namespace flexhex::quant
