#pragma once
/// A small 3-vector over any number type: exact rationals (parameters), doubles (geometry,
/// optimisation) and integers (grid coordinates).

#include <array>
#include <cstddef>
#include <ostream>
#include <utility>

namespace flexhex::core {

template <class T>
struct Vec3 {
  std::array<T, 3> c{};

  constexpr Vec3() = default;
  constexpr Vec3(T x, T y, T z) : c{std::move(x), std::move(y), std::move(z)} {}

  constexpr T& operator[](std::size_t i) { return c[i]; }
  constexpr const T& operator[](std::size_t i) const { return c[i]; }

  Vec3& operator+=(const Vec3& o) {
    for (std::size_t i = 0; i < 3; ++i) c[i] += o.c[i];
    return *this;
  }
  Vec3& operator-=(const Vec3& o) {
    for (std::size_t i = 0; i < 3; ++i) c[i] -= o.c[i];
    return *this;
  }
  Vec3& operator*=(const T& s) {
    for (std::size_t i = 0; i < 3; ++i) c[i] *= s;
    return *this;
  }
  friend Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
  friend Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
  friend Vec3 operator*(Vec3 a, const T& s) { return a *= s; }
  friend Vec3 operator*(const T& s, Vec3 a) { return a *= s; }
  friend Vec3 operator-(const Vec3& a) { return Vec3(-a.c[0], -a.c[1], -a.c[2]); }
  friend bool operator==(const Vec3& a, const Vec3& b) {
    return a.c[0] == b.c[0] && a.c[1] == b.c[1] && a.c[2] == b.c[2];
  }
  friend std::ostream& operator<<(std::ostream& os, const Vec3& v) {
    return os << '(' << v.c[0] << ", " << v.c[1] << ", " << v.c[2] << ')';
  }
};

template <class T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

template <class T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return Vec3<T>(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

/// Signed triple product (a × b) · c: six times the signed tet volume of (0, a, b, c).
template <class T>
T tripleProduct(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c) {
  return dot(cross(a, b), c);
}

using Vec3d = Vec3<double>;
using Vec3i = Vec3<long>;

}  // namespace flexhex::core
