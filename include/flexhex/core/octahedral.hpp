#pragma once
/// The rotational octahedral group Oct: the 24 signed 3×3 permutation matrices with det +1,
/// and the six signed axis directions it permutes (DESIGN §2, paper eq. 1).
///
/// A rotation is an index 0..23 (0 is the identity). Composition is named unambiguously:
/// `a.then(b)` applies a first, then b (matrix product B·A).

#include <array>
#include <cstdint>
#include <optional>
#include <ostream>

#include "flexhex/core/vec3.hpp"

namespace flexhex::core {

/// One of the three parametric axes u, v, w.
enum class Axis : std::uint8_t { kU = 0, kV = 1, kW = 2 };

inline constexpr int axisIndex(Axis a) {
  return static_cast<int>(a);
}
inline constexpr Axis axisFromIndex(int i) {
  return static_cast<Axis>(i);
}
char axisName(Axis a);

/// A signed axis direction: +u, −u, +v, −v, +w, −w (index 2·axis + (negative ? 1 : 0)).
class Direction {
 public:
  static constexpr int kCount = 6;
  constexpr Direction() = default;
  constexpr Direction(Axis axis, bool positive)
      : index_(static_cast<std::uint8_t>(2 * axisIndex(axis) + (positive ? 0 : 1))) {}
  static constexpr Direction fromIndex(int i) {
    Direction d;
    d.index_ = static_cast<std::uint8_t>(i);
    return d;
  }
  [[nodiscard]] constexpr int index() const { return index_; }
  [[nodiscard]] constexpr Axis axis() const { return axisFromIndex(index_ / 2); }
  [[nodiscard]] constexpr bool isPositive() const { return index_ % 2 == 0; }
  [[nodiscard]] constexpr int sign() const { return isPositive() ? 1 : -1; }
  [[nodiscard]] constexpr Direction opposite() const { return fromIndex(index_ ^ 1); }
  /// The unit vector of this direction.
  template <class T>
  [[nodiscard]] Vec3<T> vector() const {
    Vec3<T> v(T(0), T(0), T(0));
    v[static_cast<std::size_t>(axisIndex(axis()))] = T(sign());
    return v;
  }
  friend constexpr bool operator==(Direction, Direction) = default;
  friend std::ostream& operator<<(std::ostream& os, Direction d);

 private:
  std::uint8_t index_ = 0;
};

/// Signed-permutation matrix as integers (entries −1, 0, 1).
using IntMatrix3 = std::array<std::array<int, 3>, 3>;

class Rotation {
 public:
  static constexpr int kCount = 24;

  constexpr Rotation() = default;  ///< identity
  static constexpr Rotation identity() { return Rotation(); }
  static constexpr Rotation fromIndex(int i) {
    Rotation r;
    r.index_ = static_cast<std::uint8_t>(i);
    return r;
  }
  /// The rotation with this matrix, or nullopt if it is not in Oct.
  static std::optional<Rotation> fromMatrix(const IntMatrix3& m);
  /// Rotation by `quarterTurns` · 90° about the direction `axis` (right-hand rule).
  static Rotation aboutAxis(Direction axis, int quarterTurns);
  /// The unique rotation mapping direction a1 → b1 and a2 → b2 (a1 ⟂ a2, b1 ⟂ b2), if any.
  static std::optional<Rotation> mapping(Direction a1, Direction b1, Direction a2, Direction b2);

  [[nodiscard]] constexpr int index() const { return index_; }
  [[nodiscard]] constexpr bool isIdentity() const { return index_ == 0; }
  [[nodiscard]] const IntMatrix3& matrix() const;

  /// Apply this rotation, then `next`.
  [[nodiscard]] Rotation then(Rotation next) const;
  [[nodiscard]] Rotation inverse() const;

  [[nodiscard]] Direction apply(Direction d) const;
  template <class T>
  [[nodiscard]] Vec3<T> apply(const Vec3<T>& v) const {
    const IntMatrix3& m = matrix();
    Vec3<T> out;
    for (std::size_t i = 0; i < 3; ++i) {
      // Each row of a signed permutation has exactly one non-zero entry.
      for (std::size_t j = 0; j < 3; ++j) {
        if (m[i][j] == 1) out[i] = v[j];
        if (m[i][j] == -1) out[i] = -v[j];
      }
    }
    return out;
  }

  /// If this rotation fixes direction `axis`, the number of quarter turns about it (0..3);
  /// otherwise nullopt.
  [[nodiscard]] std::optional<int> quarterTurnsAbout(Direction axis) const;

  friend constexpr bool operator==(Rotation, Rotation) = default;
  friend std::ostream& operator<<(std::ostream& os, Rotation r);

 private:
  std::uint8_t index_ = 0;
};

}  // namespace flexhex::core
