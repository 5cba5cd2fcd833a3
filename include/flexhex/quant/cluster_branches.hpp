#pragma once
/// Non-greedy index clusters (ours, paper §7.1; docs/design.md "Non-greedy index clusters"):
/// the index rule (§4.3.2) always splits a cluster whose index is out of bounds, although
/// merging a further singularity into it could repair it too. These are the rows of that
/// second alternative, for the lazy loop's cluster branches (QuantizeOptions::clusterBranches).

#include <vector>

#include "flexhex/quant/constraint.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::quant {

/// Ways to extend an out-of-bounds cluster (index `index`, member arcs `members`) by one
/// singular arc B whose index brings it strictly closer to [low, high] (a cluster too high
/// takes a negative arc, say): in a block that meets a member A and B running along the same
/// axis, with transverse arc paths (none along that axis) joining A's ends to B's, the row
/// "those paths have length 0" (Σ q = 0 over their arcs) lays B onto A. One row per such
/// pair and block, sorted, without repeats; none for a cluster inside the bounds.
std::vector<Constraint> clusterExtensions(const tmesh::TMesh& tm, int index,
                                          const std::vector<ArcId>& members, int low, int high);

}  // namespace flexhex::quant
