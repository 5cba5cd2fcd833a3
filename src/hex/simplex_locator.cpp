// Bucket-grid point location among tets or triangles.
#include "flexhex/hex/detail/simplex_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "flexhex/core/error.hpp"

namespace flexhex::hex {
namespace {

/// Gaussian elimination with partial pivoting of M (D×D), split into the factorisation, done
/// once per simplex, and its application to a right-hand side, done per query point: the
/// right-hand side sees exactly the operations of eliminating [M | b] in one go, so the
/// coordinates are bit for bit those of a full solve, at a third of its cost.
/// Slot of the upper factor's entry (c, k), k ≥ c, and of the multiplier of row r > c in
/// column c, in `Factor`'s packed triangles.
template <int D>
constexpr int upperSlot(int c, int k) {
  return c * D - c * (c - 1) / 2 + (k - c);
}
template <int D>
constexpr int multiplierSlot(int c, int r) {
  return c * (D - 1) - c * (c - 1) / 2 + (r - c - 1);
}

template <int D>
typename SimplexLocator<D>::Factor factor(std::array<std::array<double, D>, D> m) {
  typename SimplexLocator<D>::Factor out{};
  for (int c = 0; c < D; ++c) {
    int pivot = c;
    for (int r = c + 1; r < D; ++r)
      if (std::abs(m[r][c]) > std::abs(m[pivot][c])) pivot = r;
    if (m[pivot][c] == 0) {
      out.singular = true;
      return out;
    }
    std::swap(m[c], m[pivot]);
    out.pivot[c] = static_cast<std::int8_t>(pivot);
    for (int r = c + 1; r < D; ++r) {
      const double f = m[r][c] / m[c][c];
      for (int k = c; k < D; ++k) m[r][k] -= f * m[c][k];
      out.multiplier[multiplierSlot<D>(c, r)] = f;
    }
  }
  for (int c = 0; c < D; ++c)
    for (int k = c; k < D; ++k) out.upper[upperSlot<D>(c, k)] = m[c][k];
  return out;
}

template <int D>
void applyFactor(const typename SimplexLocator<D>::Factor& fa, std::array<double, D>& b) {
  for (int c = 0; c < D; ++c) {
    std::swap(b[c], b[fa.pivot[c]]);
    for (int r = c + 1; r < D; ++r) b[r] -= fa.multiplier[multiplierSlot<D>(c, r)] * b[c];
  }
  for (int c = D - 1; c >= 0; --c) {
    for (int k = c + 1; k < D; ++k) b[c] -= fa.upper[upperSlot<D>(c, k)] * b[k];
    b[c] /= fa.upper[upperSlot<D>(c, c)];
  }
}

/// The float nearest to x on the side of `direction` (x itself if exactly representable).
float roundedTowards(double x, float direction) {
  const auto f = static_cast<float>(x);
  if (direction < 0 ? static_cast<double>(f) <= x : static_cast<double>(f) >= x) return f;
  return std::nextafter(f, direction);
}

}  // namespace

template <int D>
SimplexLocator<D>::SimplexLocator(std::vector<Simplex> simplices) {
  if (simplices.empty()) return;
  origins_.reserve(simplices.size());
  factors_.reserve(simplices.size());
  boxes_.reserve(simplices.size());
  for (const Simplex& x : simplices) {
    std::array<std::array<double, D>, D> m{};
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) m[r][c] = x[c + 1][r] - x[0][r];
    origins_.push_back(x[0]);
    factors_.push_back(factor<D>(m));
    std::array<Point, 2> box{x[0], x[0]};
    for (const Point& p : x)
      for (int a = 0; a < D; ++a) {
        box[0][a] = std::min(box[0][a], p[a]);
        box[1][a] = std::max(box[1][a], p[a]);
      }
    double size = 0;
    for (int a = 0; a < D; ++a) size = std::max(size, box[1][a] - box[0][a]);
    std::array<std::array<float, D>, 2> widened{};
    constexpr float kInf = std::numeric_limits<float>::infinity();
    for (int a = 0; a < D; ++a) {
      widened[0][a] = roundedTowards(box[0][a] - 1e-7 * size, -kInf);
      widened[1][a] = roundedTowards(box[1][a] + 1e-7 * size, kInf);
    }
    boxes_.push_back(widened);
  }
  lo_.fill(std::numeric_limits<double>::infinity());
  hi_.fill(-std::numeric_limits<double>::infinity());
  for (const Simplex& s : simplices)
    for (const Point& p : s)
      for (int a = 0; a < D; ++a) {
        lo_[a] = std::min(lo_[a], p[a]);
        hi_[a] = std::max(hi_[a], p[a]);
      }
  // About two simplices per bucket.
  const double perAxis =
      std::max(1.0, std::pow(static_cast<double>(simplices.size()) / 2.0, 1.0 / D));
  for (int a = 0; a < D; ++a) cells_[a] = static_cast<long>(std::ceil(perAxis));
  long total = 1;
  for (int a = 0; a < D; ++a) total *= cells_[a];
  std::vector<std::uint32_t> counts(static_cast<std::size_t>(total) + 1, 0);
  auto forCells = [&](const Simplex& s, auto&& visit) {
    Point slo = s[0], shi = s[0];
    for (const Point& p : s)
      for (int a = 0; a < D; ++a) {
        slo[a] = std::min(slo[a], p[a]);
        shi[a] = std::max(shi[a], p[a]);
      }
    const std::array<long, D> c0 = cellOf(slo), c1 = cellOf(shi);
    std::array<long, D> c = c0;
    while (true) {
      long index = 0;
      for (int a = D - 1; a >= 0; --a) index = index * cells_[a] + c[a];
      visit(static_cast<std::size_t>(index));
      int a = 0;
      while (a < D && ++c[a] > c1[a]) {
        c[a] = c0[a];
        ++a;
      }
      if (a == D) break;
    }
  };
  for (const Simplex& s : simplices) forCells(s, [&](std::size_t i) { ++counts[i + 1]; });
  for (std::size_t i = 1; i < counts.size(); ++i) counts[i] += counts[i - 1];
  offsets_ = counts;
  items_.resize(offsets_.back());
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t k = 0; k < simplices.size(); ++k)
    forCells(simplices[k],
             [&](std::size_t i) { items_[fill[i]++] = static_cast<std::uint32_t>(k); });
}

template <int D>
std::array<long, D> SimplexLocator<D>::cellOf(const Point& p) const {
  std::array<long, D> c{};
  for (int a = 0; a < D; ++a) {
    const double extent = hi_[a] - lo_[a];
    const double f = extent > 0 ? (p[a] - lo_[a]) / extent : 0.0;
    c[a] = std::clamp(static_cast<long>(std::floor(f * static_cast<double>(cells_[a]))), 0L,
                      cells_[a] - 1);
  }
  return c;
}

template <int D>
std::array<double, D + 1> SimplexLocator<D>::barycentric(std::size_t s, const Point& p) const {
  const Point& origin = origins_[s];
  std::array<double, D> b{};
  for (int r = 0; r < D; ++r) b[r] = p[r] - origin[r];
  std::array<double, D + 1> w{};
  if (factors_[s].singular) {
    w.fill(-std::numeric_limits<double>::infinity());
    return w;
  }
  applyFactor<D>(factors_[s], b);
  w[0] = 1;
  for (int c = 0; c < D; ++c) {
    w[c + 1] = b[c];
    w[0] -= b[c];
  }
  return w;
}

template <int D>
typename SimplexLocator<D>::Hit SimplexLocator<D>::locate(const Point& p) const {
  Hit best;
  if (origins_.empty()) return best;
  best.outside = std::numeric_limits<double>::infinity();
  const std::array<long, D> center = cellOf(p);
  std::size_t own = 0;
  for (int a = D - 1; a >= 0; --a)
    own = own * static_cast<std::size_t>(cells_[a]) + static_cast<std::size_t>(center[a]);
  // The simplex s if p is less far outside it than outside the best so far (first wins ties).
  auto consider = [&](std::size_t s) {
    const std::array<double, D + 1> w = barycentric(s, p);
    const double out = -*std::min_element(w.begin(), w.end());
    if (out < best.outside) {
      best.outside = out;
      best.simplex = static_cast<std::int64_t>(s);
      best.weights = w;
    }
  };
  // Fast path: only the own bucket's simplices whose box (widened by 1e-7 of its size) holds
  // p. A simplex whose widened box misses p has p outside by a barycentric weight of at least
  // 1e-7 / D (see `boxes_`), far from the 1e-12 below, so if one of the boxed simplices holds p
  // the full scan would choose the same one (the first with the least `outside`).
  for (std::uint32_t k = offsets_[own]; k < offsets_[own + 1]; ++k) {
    const std::uint32_t s = items_[k];
    bool inBox = true;
    for (int a = 0; a < D; ++a)
      inBox = inBox && p[a] >= static_cast<double>(boxes_[s][0][a]) &&
              p[a] <= static_cast<double>(boxes_[s][1][a]);
    if (!inBox) continue;
    consider(s);
  }
  const bool found = best.outside <= 1e-12;
  if (!found) best = Hit{-1, {}, std::numeric_limits<double>::infinity()};
  // Own bucket first; widen to the neighbours only if p is in none of its simplices.
  for (long radius = 0; radius <= 1 && !found; ++radius) {
    std::array<long, D> c0{}, c1{};
    for (int a = 0; a < D; ++a) {
      c0[a] = std::max(0L, center[a] - radius);
      c1[a] = std::min(cells_[a] - 1, center[a] + radius);
    }
    std::array<long, D> c = c0;
    while (true) {
      long index = 0;
      for (int a = D - 1; a >= 0; --a) index = index * cells_[a] + c[a];
      for (std::uint32_t k = offsets_[static_cast<std::size_t>(index)];
           k < offsets_[static_cast<std::size_t>(index) + 1]; ++k) {
        consider(items_[k]);
      }
      int a = 0;
      while (a < D && ++c[a] > c1[a]) {
        c[a] = c0[a];
        ++a;
      }
      if (a == D) break;
    }
    if (best.outside <= 1e-12) break;
  }
  // Far from every simplex of the neighbourhood (a hole in the domain's bounding box, or a
  // point well off the domain): the nearest simplex is searched among all of them.
  if (best.outside > 1e-6) {
    for (std::size_t s = 0; s < origins_.size(); ++s) {
      consider(s);
    }
  }
  if (best.simplex < 0) return best;
  double sum = 0;
  for (double& w : best.weights) sum += (w = std::max(w, 0.0));
  for (double& w : best.weights) w /= sum;
  best.outside = std::max(best.outside, 0.0);
  return best;
}

template class SimplexLocator<2>;
template class SimplexLocator<3>;

}  // namespace flexhex::hex
