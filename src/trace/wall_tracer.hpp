#pragma once
// Internal to trace/: wall fronts on a RefinableMesh, grown in order of travelled parametric
// distance with the motorcycle rule (see flexhex/trace/trace.hpp for the contract).

#include <cstdint>
#include <queue>
#include <vector>

#include "refinable_mesh.hpp"

namespace flexhex::trace::detail {

/// A front: the wall sheet in the axis plane `axis` of chart `chart` reached tet edge (a, b)
/// (which lies in that plane) after travelling `distance`; it tries to continue across it.
struct Front {
  double distance = 0;
  std::uint64_t sequence = 0;
  Index a = kNone, b = kNone;
  Index chart = kNone;
  int axis = 0;
};

struct FrontOrder {
  bool operator()(const Front& x, const Front& y) const {
    if (x.distance != y.distance) return x.distance > y.distance;
    return x.sequence > y.sequence;
  }
};

struct TracerCounts {
  std::size_t seedFaces = 0, popped = 0, stopped = 0;
};

class WallTracer {
 public:
  explicit WallTracer(RefinableMesh& mesh) : mesh_(mesh) {}

  /// Seeds the axis planes through an axis-aligned edge (singular or feature) in every tet
  /// around it, splitting tets the planes cross. Throws kNotAligned if the edge is not
  /// axis-aligned in some tet.
  void seedEdge(Index a, Index b);
  /// Seeds the three axis planes through a vertex.
  void seedVertex(Index v);
  /// Seeds the plane `axis` = `value` of tet t's chart across tet t (which it must cut).
  void seedCut(Index t, int axis, const Rational& value);
  /// While set, fronts cross walls instead of stopping at them (the motorcycle rule is off):
  /// used for the cuts of toroidal blocks, so that one cut severs every block around a loop
  /// at the same place instead of each block getting its own cut (which leaves slivers of
  /// blocks between nearby cuts).
  void setCrossWalls(bool on) { crossWalls_ = on; }
  /// Grows all fronts until none is left. Stops early (returns false) once the mesh has more
  /// than `maxLiveTets` tets.
  bool propagate(std::size_t maxLiveTets);

  [[nodiscard]] const TracerCounts& counts() const { return counts_; }

 private:
  struct FanTet {
    Index tet;
    Index x, y;  ///< corners off the edge: x shared with the previous tet, y with the next
    core::Rotation toStart;  ///< maps this tet's chart to the start tet's chart
  };
  /// Tets around edge (a, b) in rotational order from t0; false if the fan is open (boundary)
  /// or does not close with the identity rotation (singular).
  bool walkFan(Index a, Index b, Index t0, std::vector<FanTet>& fan);
  void processFront(const Front& front);
  void processEdge(const Front& front, Index a, Index b);
  /// Marks face (a, b, z) as a wall at `distance` (if it is not one yet) and pushes fronts
  /// on its edges. Returns whether it was new.
  bool placeWall(Index a, Index b, Index z, Index chart, int axis, double distance,
                 bool pushAllEdges);
  void push(Index a, Index b, Index chart, int axis, double distance);

  RefinableMesh& mesh_;
  std::priority_queue<Front, std::vector<Front>, FrontOrder> queue_;
  std::uint64_t sequence_ = 0;
  TracerCounts counts_;
  // Scratch buffers reused by every front step (the hot path): tets around an edge, the
  // ordered fan, the pieces of a split edge.
  std::vector<Index> scratch_, around_;
  std::vector<FanTet> fan_;
  std::vector<std::array<Index, 2>> pieces_;
  bool crossWalls_ = false;
};

}  // namespace flexhex::trace::detail
