#pragma once
/// Interior singular curves of a T-mesh as chains of arcs. Padding preservation is a property
/// of whole curves, not of single arcs: a curve may get shorter at its boundary end (its first
/// arcs collapse onto the end point), but it may not reach the boundary anywhere else, nor
/// vanish by collapsing entirely onto a boundary point.

#include <vector>

#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::tmesh {

/// A maximal chain of interior, non-feature singular arcs joined at nodes where exactly two
/// such arcs meet and that are not singular nodes (branch points or curve ends).
struct ArcCurve {
  std::vector<ArcId> arcs;    ///< in order along the curve
  std::vector<NodeId> nodes;  ///< arcs.size() + 1 nodes (first == last if closed)
  bool closed = false;
};

/// Whether an arc is part of an interior singular curve in the sense above.
bool isInteriorSingularArc(const Arc& arc);

std::vector<ArcCurve> interiorSingularCurves(const TMesh& tm);

}  // namespace flexhex::tmesh
