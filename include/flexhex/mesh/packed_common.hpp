#pragma once
/// A few parameter values of a mesh::ParamStore brought to their common denominator on machine
/// words: value i = num(i) / (2^shift() · odd()), shift the largest power of two and odd the
/// lcm of the odd parts of the denominators. Integer arithmetic on the numerators then replaces
/// rational arithmetic in exact predicates (volumes, face transitions). Packed values are read
/// from their words; the store's pool values (wide numerators, odd parts of 64 bits or more,
/// as midpoint subdivision makes them) from their pool words, with a GMP gcd for a wide odd
/// part's lcm only.
/// Declines (false) for numbers beyond core::WideInt's capacity.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>

#include "flexhex/core/wide_int.hpp"
#include "flexhex/mesh/param_store.hpp"

namespace flexhex::mesh {

class PackedCommon {
 public:
  static constexpr std::size_t kMaxValues = 18;

  /// The values (at most kMaxValues) named by (tet, value index) pairs.
  bool assign(const ParamStore& params, std::span<const std::pair<core::TetId, std::size_t>> refs);

  [[nodiscard]] const core::WideInt& num(std::size_t i) const { return num_[i]; }
  [[nodiscard]] int shift() const { return shift_; }
  [[nodiscard]] const core::WideInt& odd() const { return odd_; }
  /// The distinct odd parts > 1 below 2^64 (with oddFactorsComplete(): all of them, so every
  /// prime factor of odd() divides one of these).
  [[nodiscard]] std::span<const std::uint64_t> oddFactors() const {
    return {smallOdds_.data(), static_cast<std::size_t>(numSmallOdds_)};
  }
  [[nodiscard]] bool oddFactorsComplete() const { return numWideOdds_ == 0; }

 private:
  bool addWideOdd(const core::WideInt& o, int& slot);

  std::array<core::WideInt, kMaxValues> num_;
  std::array<int, kMaxValues> shifts_{};
  /// Per value: -1 (odd part 1), k < kMaxValues (smallOdds_[k]) or kMaxValues + k (wideOdds_[k]).
  std::array<int, kMaxValues> slot_{};
  std::array<std::uint64_t, kMaxValues> smallOdds_{};
  std::array<core::WideInt, kMaxValues> wideOdds_;
  std::array<core::WideInt, 2 * kMaxValues> factors_;  ///< odd_ / the odd part of each slot
  int numSmallOdds_ = 0, numWideOdds_ = 0;
  core::WideInt odd_, scratch_;
  int shift_ = 0;
};

}  // namespace flexhex::mesh
