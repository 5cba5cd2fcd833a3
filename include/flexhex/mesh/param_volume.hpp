#pragma once
/// Exact parametric tet volumes on machine words, read straight from the packed parameters
/// (issue #12). A tet's values are n_i / (2^s_i · q_i); over the common denominator
/// 2^S · Q (S = max s_i, Q = lcm of the odd q_i) its volume ×6 is an integer N over
/// 2^3S · Q^3, computed with core::WideInt (no GMP, no gcd). Sums over many tets add the N of
/// tets with the same Q as integers, so only a few rationals are ever reduced. Exact for every
/// input: a tet with a GMP fallback value, or words beyond WideInt's capacity, takes the
/// rational path of mesh::parametricVolume6 instead.

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "flexhex/core/wide_int.hpp"
#include "flexhex/mesh/packed_common.hpp"
#include "flexhex/mesh/param_store.hpp"

namespace flexhex::mesh {

/// 6 × the volume of one tet as num() / (2^shift() · odd()^3). Large (scratch integers
/// included): reuse one instance across tets.
class PackedVolume6 {
 public:
  /// False if a value of t is not packed or a word count would be exceeded (then nothing
  /// is known; use parametricVolume6).
  bool assign(const ParamStore& params, core::TetId t);
  [[nodiscard]] int sign() const { return num_.sign(); }
  [[nodiscard]] const core::WideInt& num() const { return num_; }
  [[nodiscard]] int shift() const { return shift_; }
  [[nodiscard]] const core::WideInt& odd() const { return common_.odd(); }
  /// The value in lowest terms.
  [[nodiscard]] core::Rational toRational() const;

 private:
  PackedCommon common_;
  core::WideInt num_;
  int shift_ = 0;
  std::array<core::WideInt, 9> edge_;
  core::WideInt a_, b_;
};

/// Exact sum of tet volumes ×6.
class Volume6Sum {
 public:
  void add(const ParamStore& params, core::TetId t);
  /// The sum in lowest terms.
  [[nodiscard]] core::Rational value() const;

 private:
  /// Σ acc / (2^shift · odd^3) over the tets whose lcm of odd factors is `odd`.
  struct Bucket {
    core::WideInt odd;
    mpz_class acc;
    int shift = 0;
  };
  PackedVolume6 volume_;
  std::vector<Bucket> buckets_;
  std::unordered_multimap<std::uint64_t, std::size_t> index_;  ///< hash of odd → bucket
  core::Rational rest_;                                        ///< tets off the packed path
  mpz_class term_;
};

/// The sign of t's parametric volume (what the reader's orientation check needs): decided by
/// filteredVolumeSign where it can, else exactly on words (or rationals).
int parametricVolumeSign(const ParamStore& params, core::TetId t);

inline constexpr int kSignUnknown = 2;
/// The sign of t's parametric volume from a double evaluation with a rigorous error bound
/// (a static filter, as in Shewchuk's or CGAL's filtered predicates): ±1 where the computed
/// value is farther from zero than the bound, kSignUnknown otherwise (near-zero or zero
/// volumes, magnitudes where underflow could matter). Never a wrong sign.
int filteredVolumeSign(const ParamStore& params, core::TetId t);

}  // namespace flexhex::mesh
