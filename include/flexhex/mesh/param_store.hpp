#pragma once
/// Packed exact corner parameters (issue #12): 12 rationals per tet in fixed 32-byte slots —
/// numerator and denominator as 128-bit integers when they fit (every parameter of the samples
/// and their subdivisions), otherwise an index into a side table of GMP rationals. A GMP
/// rational costs 32 bytes of struct plus its limbs (48–64 bytes per value); a slot 32.
/// Values are kept in lowest terms, so equal values have equal slots and reading one back is
/// a copy, no gcd.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "flexhex/core/id.hpp"
#include "flexhex/core/rational.hpp"

namespace flexhex::mesh {

/// Corner parameters of one tet, in that tet's chart, in the tet's corner order.
using TetParams = std::array<core::Vec3Q, 4>;

class ParamStore {
 public:
  static constexpr std::size_t kValuesPerTet = 12;

  [[nodiscard]] std::size_t size() const { return slots_.size() / kValuesPerTet; }
  [[nodiscard]] bool empty() const { return slots_.empty(); }
  [[nodiscard]] core::IdRange<core::TetId> ids() const {
    return core::IdRange<core::TetId>(size());
  }
  void reserve(std::size_t tets) { slots_.reserve(tets * kValuesPerTet); }
  /// Shrinks, or grows with zero parameters.
  void resize(std::size_t tets);
  void clear();

  /// Appends one tet's parameters and returns its id.
  core::TetId push_back(const TetParams& p);

  /// A copy of t's parameters (the materialized rationals). Const, so that writing into the
  /// copy (`params[t][c][k] = x`, which would change nothing) does not compile: use set().
  [[nodiscard]] const TetParams operator[](core::TetId t) const {
    TetParams p;
    load(t, p);
    return p;
  }
  /// Writes t's parameters into `out`, reusing its integers' storage (no allocation once they
  /// have grown to the values' size): for loops over many tets.
  void load(core::TetId t, TetParams& out) const;
  [[nodiscard]] const core::Vec3Q corner(core::TetId t, int c) const;
  [[nodiscard]] const core::Rational value(core::TetId t, int c, int axis) const;

  void set(core::TetId t, const TetParams& p);
  void set(core::TetId t, int c, const core::Vec3Q& q);
  void set(core::TetId t, int c, int axis, const core::Rational& q);
  /// Loads t's parameters, lets f change them, stores them back.
  template <class F>
  void update(core::TetId t, F&& f) {
    TetParams p;
    load(t, p);
    f(p);
    set(t, p);
  }

  /// If every parameter of t is n / 2^s with |n| < 2^62 and s <= 62, writes the numerators at
  /// the largest s (all below 2^62, in corner-major order) and returns true: the int64 fast
  /// paths of core/dyadic.hpp without reading GMP values.
  bool smallDyadics(core::TetId t, std::span<std::int64_t, kValuesPerTet> out, int& shift) const;

  /// Values that do not fit a slot (kept as GMP rationals).
  [[nodiscard]] std::size_t fallbackCount() const { return fallback_.size(); }

  friend bool operator==(const ParamStore& a, const ParamStore& b);

 private:
  __extension__ using Int128 = __int128;
  __extension__ using UInt128 = unsigned __int128;
  /// den > 0: the value num / den in lowest terms. den == 0: num is an index into fallback_.
  struct Slot {
    Int128 num = 0;
    UInt128 den = 1;
  };

  [[nodiscard]] static std::size_t at(core::TetId t, int c, int axis) {
    return t.index() * kValuesPerTet + static_cast<std::size_t>(3 * c + axis);
  }
  void store(Slot& s, const core::Rational& q);
  void read(const Slot& s, core::Rational& q) const;

  std::vector<Slot> slots_;
  std::vector<core::Rational> fallback_;
};

}  // namespace flexhex::mesh
