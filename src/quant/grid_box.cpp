#include "flexhex/quant/grid_box.hpp"

#include <algorithm>

namespace flexhex::quant {

long LocalBox::count() const {
  long n = 1;
  for (int k = 0; k < dim; ++k) n *= std::max(0L, hi[k] - lo[k] + 1);
  return n;
}

LocalBox intersect(const LocalBox& a, const LocalBox& b) {
  LocalBox r = a;
  for (int k = 0; k < a.dim; ++k) {
    r.lo[k] = std::max(a.lo[k], b.lo[k]);
    r.hi[k] = std::min(a.hi[k], b.hi[k]);
  }
  return r;
}

std::vector<LocalBox> subtract(const LocalBox& a, const LocalBox& b) {
  const LocalBox c = intersect(a, b);
  if (c.isEmpty()) return {a};
  if (a.dim == 0) return {};
  std::vector<LocalBox> out;
  // Peel slabs off a along axis 0, then axis 1, around the common part c.
  LocalBox rest = a;
  for (int k = 0; k < a.dim; ++k) {
    if (rest.lo[k] < c.lo[k]) {
      LocalBox s = rest;
      s.hi[k] = c.lo[k] - 1;
      out.push_back(s);
      rest.lo[k] = c.lo[k];
    }
    if (rest.hi[k] > c.hi[k]) {
      LocalBox s = rest;
      s.lo[k] = c.hi[k] + 1;
      out.push_back(s);
      rest.hi[k] = c.hi[k];
    }
  }
  return out;
}

std::vector<LocalBox> subtractAll(const LocalBox& a, const std::vector<LocalBox>& bs) {
  std::vector<LocalBox> pieces{a};
  for (const LocalBox& b : bs) {
    std::vector<LocalBox> next;
    for (const LocalBox& p : pieces) {
      std::vector<LocalBox> d = subtract(p, b);
      next.insert(next.end(), d.begin(), d.end());
    }
    pieces = std::move(next);
    if (pieces.empty()) break;
  }
  return pieces;
}

Box3 intersect(const Box3& a, const Box3& b) {
  Box3 r;
  for (int i = 0; i < 3; ++i) {
    r.lo[i] = std::max(a.lo[i], b.lo[i]);
    r.hi[i] = std::min(a.hi[i], b.hi[i]);
  }
  return r;
}

Vec3i Placement::point(long s, long t) const {
  Vec3i p = origin;
  if (dim >= 1) p += dirs[0].vector<long>() * s;
  if (dim >= 2) p += dirs[1].vector<long>() * t;
  return p;
}

Box3 Placement::toBlock(const LocalBox& box) const {
  const Vec3i a = point(box.lo[0], box.lo[1]);
  const Vec3i b = point(box.hi[0], box.hi[1]);
  Box3 r;
  for (int i = 0; i < 3; ++i) {
    r.lo[i] = std::min(a[i], b[i]);
    r.hi[i] = std::max(a[i], b[i]);
  }
  return r;
}

LocalBox Placement::toLocal(const Box3& box) const {
  LocalBox r;
  r.dim = dim;
  for (int k = 0; k < dim; ++k) {
    const int axis = core::axisIndex(dirs[k].axis());
    const long s = dirs[k].sign();
    const long a = (box.lo[axis] - origin[axis]) * s;
    const long b = (box.hi[axis] - origin[axis]) * s;
    r.lo[k] = std::min(a, b);
    r.hi[k] = std::max(a, b);
  }
  return r;
}

}  // namespace flexhex::quant
