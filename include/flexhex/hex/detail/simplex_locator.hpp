#pragma once
/// Point location among simplices (tets in 3D, triangles in 2D) by a uniform bucket grid over
/// their bounding boxes. Used to map parameter points back to object space through the
/// piecewise-linear seamless map: locate the point's simplex in parameter space, then
/// interpolate the object positions of its corners with the same barycentric coordinates.

#include <array>
#include <cstdint>
#include <vector>

#include "flexhex/core/vec3.hpp"

namespace flexhex::hex {

template <int D>
class SimplexLocator {
 public:
  using Point = std::array<double, D>;
  using Simplex = std::array<Point, D + 1>;

  /// The simplices in parameter space; each must be non-degenerate.
  explicit SimplexLocator(std::vector<Simplex> simplices);

  struct Hit {
    std::int64_t simplex = -1;            ///< index into the constructor's list; −1 if empty
    std::array<double, D + 1> weights{};  ///< barycentric, clamped to ≥ 0 and renormalised
    double outside = 0;                   ///< how far outside (−min raw weight; 0 if inside)
  };

  /// The simplex containing p, or if none does, the one p is least outside of among the
  /// simplices of p's bucket and its neighbours (p off the domain by rounding).
  [[nodiscard]] Hit locate(const Point& p) const;

  [[nodiscard]] std::size_t size() const { return origins_.size(); }

  /// A simplex's edge matrix after elimination with partial pivoting (simplex_locator.cpp),
  /// packed: only the triangle of each factor that elimination fills (a 10⁷-tet map keeps one
  /// per tet, so 80 instead of 160 bytes is ~0.8 GB).
  struct Factor {
    std::array<double, D*(D + 1) / 2> upper{};       ///< row-major upper triangle, diagonal incl.
    std::array<double, D*(D - 1) / 2> multiplier{};  ///< per column c the factors of rows > c
    std::array<std::int8_t, D> pivot{};              ///< row swapped into place per column
    bool singular = false;
  };

 private:
  [[nodiscard]] std::array<double, D + 1> barycentric(std::size_t s, const Point& p) const;
  [[nodiscard]] std::array<long, D> cellOf(const Point& p) const;

  /// Per simplex its first corner (the factor holds the edges to the others).
  std::vector<Point> origins_;
  std::vector<Factor> factors_;
  /// Per simplex its bounding box widened by 1e-7 of its largest extent E, stored in floats
  /// rounded outwards (so still a superset). A point beyond the widened box by δ along an axis
  /// where the corners span e ≤ E has its negative weights sum to at least δ / e, so one of
  /// them is ≤ −δ / (D e) ≤ −1e-7 / D.
  std::vector<std::array<std::array<float, D>, 2>> boxes_;
  Point lo_{}, hi_{};
  std::array<long, D> cells_{};
  std::vector<std::uint32_t> offsets_, items_;
};

extern template class SimplexLocator<2>;
extern template class SimplexLocator<3>;

}  // namespace flexhex::hex
