#pragma once
/// Packed exact corner parameters (issue #12 items 1-2). A seamless map's values are
/// n / (2^s · q): dyadic, or over one of few odd factors q (femur-shell0: ~90-bit numerators
/// over 2^43 · one of ~200 odd 44-bit factors, one per chart, several per tet). So a value is
/// a 128-bit numerator and a 32-bit code (the power of two and the index of q in a table of
/// the store's distinct odd factors below 2^64): 20 bytes, where a GMP rational takes 32 bytes
/// of struct and 16–32 of limbs. Values that do not fit (a numerator of 127 bits or more, an
/// odd factor of 64 bits or more, ...) stay GMP rationals in a side table. Values are in
/// lowest terms, so reading one back is a copy (no gcd).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "flexhex/core/id.hpp"
#include "flexhex/core/rational.hpp"

namespace flexhex::mesh {

/// Corner parameters of one tet, in that tet's chart, in the tet's corner order.
using TetParams = std::array<core::Vec3Q, 4>;

class ParamStore {
 public:
  static constexpr std::size_t kValuesPerTet = 12;

  [[nodiscard]] std::size_t size() const { return tets_.size(); }
  [[nodiscard]] bool empty() const { return tets_.empty(); }
  [[nodiscard]] core::IdRange<core::TetId> ids() const {
    return core::IdRange<core::TetId>(size());
  }
  void reserve(std::size_t tets) { tets_.reserve(tets); }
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

  /// Values kept as GMP rationals (those that do not fit the packed form).
  [[nodiscard]] std::size_t fallbackCount() const { return fallback_.size(); }

  friend bool operator==(const ParamStore& a, const ParamStore& b);

 private:
  /// den[i]: bits 0–6 the power of two, bits 7–31 the index into odds_ (0: no odd factor);
  /// kFallback: the value is fallback_[num[2i]].
  static constexpr std::uint32_t kFallback = 0xffffffff;
  static constexpr std::uint32_t kMaxOdds = (std::uint32_t{1} << 25) - 1;
  struct PackedTet {
    std::array<std::uint64_t, 2 * kValuesPerTet> num{};  ///< (low, high) words, two's complement
    std::array<std::uint32_t, kValuesPerTet> den{};
  };

  void store(PackedTet& tet, std::size_t i, const core::Rational& q);
  void read(const PackedTet& tet, std::size_t i, core::Rational& q) const;
  [[nodiscard]] std::uint64_t oddOf(std::uint32_t code) const { return odds_[code >> 7]; }

  std::vector<PackedTet> tets_;
  std::vector<core::Rational> fallback_;
  std::vector<std::uint64_t> odds_{1};  ///< distinct odd factors; odds_[0] = 1
  std::unordered_map<std::uint64_t, std::uint32_t> oddIndex_;  ///< odds_ → index
};

}  // namespace flexhex::mesh
