#pragma once
/// Integer boxes used by the bundled integer-grid graph: element-local boxes of dimension
/// 0–2 and axis-aligned boxes in block coordinates (inclusive bounds).

#include <array>
#include <vector>

#include "flexhex/core/id.hpp"
#include "flexhex/core/octahedral.hpp"
#include "flexhex/core/vec3.hpp"

namespace flexhex::quant {

using core::ArcId;
using core::BlockId;
using core::NodeId;
using core::PatchId;
using core::Vec3i;

/// A box in an element's local coordinates: dim 0 (a node: no coordinates), 1 (an arc: t) or
/// 2 (a patch: s, t). Bounds are inclusive.
struct LocalBox {
  int dim = 0;
  std::array<long, 2> lo{0, 0};
  std::array<long, 2> hi{0, 0};

  [[nodiscard]] bool isEmpty() const {
    for (int k = 0; k < dim; ++k)
      if (lo[k] > hi[k]) return true;
    return false;
  }
  [[nodiscard]] long count() const;
  friend bool operator==(const LocalBox&, const LocalBox&) = default;
};

/// Intersection (same dim).
LocalBox intersect(const LocalBox& a, const LocalBox& b);
/// a \ b as disjoint boxes (at most 4).
std::vector<LocalBox> subtract(const LocalBox& a, const LocalBox& b);
/// a \ (union of bs) as disjoint boxes.
std::vector<LocalBox> subtractAll(const LocalBox& a, const std::vector<LocalBox>& bs);

/// An axis-aligned box in block coordinates, inclusive.
struct Box3 {
  Vec3i lo, hi;
  [[nodiscard]] bool isEmpty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
};

Box3 intersect(const Box3& a, const Box3& b);

/// How an element's local coordinates sit in a block: p = origin + Σ_k local[k]·dirs[k].
struct Placement {
  int dim = 0;
  Vec3i origin;
  std::array<core::Direction, 2> dirs{};

  [[nodiscard]] Box3 toBlock(const LocalBox& box) const;
  /// Inverse of toBlock for a box inside the element's plane/line.
  [[nodiscard]] LocalBox toLocal(const Box3& box) const;
  [[nodiscard]] Vec3i point(long s, long t) const;
};

}  // namespace flexhex::quant
