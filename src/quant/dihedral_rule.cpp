#include "flexhex/quant/dihedral_rule.hpp"

#include <array>
#include <set>
#include <string>

#include "check_support.hpp"

namespace flexhex::quant {
namespace {

/// Dihedral demand at an interior point of an arc or patch (nodes are never edge midpoints).
double edgeDemand(const IntegerGridGraph& g, const ObjectAngles& angles, ElementIndex e) {
  switch (g.kind(e)) {
    case ElementKind::kArc:
      return angles.arcEdge[g.arc(e)];
    case ElementKind::kPatch:
      return angles.patchEdge[g.patch(e)];
    case ElementKind::kNode:
      break;
  }
  return 0;
}

}  // namespace

int hexesAroundEdge(const tmesh::TMesh& tm, const IntegerGridGraph& g, const BundleSearch& search) {
  const detail::BlockPositions positions = detail::blockPositions(g, search);
  int hexes = 0;
  for (const auto& [b, p] : positions) {
    const Vec3i e = blockExtent(tm, BlockId(b), g.q()) * g.resolution();
    int around = 1;
    for (int axis = 0; axis < 3; ++axis) {
      if (e[axis] == 0)
        around = 0;
      else if (p[axis] % 2 == 0 && p[axis] != 0 && p[axis] != e[axis])
        around *= 2;  // an even coordinate inside the block: cells on both sides
    }
    hexes += around;
  }
  return hexes;
}

std::vector<StructureViolation> findDihedralViolations(const tmesh::TMesh& tm,
                                                       const IntegerGridGraph& g,
                                                       const ObjectAngles& angles) {
  std::vector<StructureViolation> out;
  detail::SettledPoints done;
  auto demandOf = [&](ElementIndex el) { return edgeDemand(g, angles, el); };
  auto analyse = [&](ElementIndex e, const LocalBox& point) {
    if (done.contains({e, point.lo}) || !detail::isLinked(g, e, point)) return;
    BundleSearch search(g);
    search.addStart(e, point);
    search.run([](ElementIndex) { return true; }, [](std::int32_t) { return true; });
    const auto [tightest, demand] = detail::settleAndFindTightest(search, done, demandOf);
    const int hexes = hexesAroundEdge(tm, g, search);
    const int needed = minimumHexesAroundEdge(demand);
    if (hexes == 0 || hexes >= needed) return;
    detail::separateFromRoot(tm, g, search.state(tightest), demand, demandOf, 1e-9,
                             "a hex edge keeps " + std::to_string(hexes) +
                                 " hex(es) around it for a dihedral angle of " +
                                 std::to_string(demand) + " (needs " + std::to_string(needed) + ")",
                             out);
  };
  // Only points some link touches can merge: enumerate the hex-edge midpoints (exactly one
  // odd coordinate at resolution 2; local parity equals block parity) of the link overlaps.
  if (g.resolution() != 2) return out;
  for (std::uint32_t i = 0; i < g.numIncidences(); ++i) {
    const Incidence& inc = g.incidence(i);
    for (const Link& l : g.links(i)) {
      const LocalBox box = inc.placement.toLocal(l.overlap);
      if (box.dim == 0) continue;
      const long t1 = box.dim == 2 ? box.hi[1] : 0;
      for (long t = box.dim == 2 ? box.lo[1] : 0; t <= t1; ++t)
        for (long s = box.lo[0]; s <= box.hi[0]; ++s) {
          const int odd =
              static_cast<int>(s % 2 != 0) + static_cast<int>(box.dim == 2 && t % 2 != 0);
          if (odd == 1) analyse(inc.element, LocalBox{box.dim, {s, t}, {s, t}});
        }
    }
  }
  return out;
}

}  // namespace flexhex::quant
