#pragma once
/// Exact coprimality of a numerator and an odd denominator part, as the .hexex parser needs it
/// to keep wide values in lowest terms (issue #12). Subdivided files' wide values have odd
/// parts q1 · q2 of two words, products of odd factors that the file's packed values already
/// use; once such a part is split into two word factors (found among the given candidates, and
/// remembered), gcd(n, q1 · q2) = 1 is decided by two word gcds: every prime factor of the part
/// divides q1 or q2. Other parts take a GMP gcd on read-only views of the words.

#include <array>
#include <cstdint>
#include <span>
#include <unordered_map>

#include "flexhex/core/rational.hpp"
#include "flexhex/core/wide_int.hpp"

namespace flexhex::core {

class CoprimeTest {
 public:
  /// Whether gcd(num, odd) = 1, for num != 0 and odd odd and > 0. `candidates` (odd factors
  /// below 2^64, e.g. mesh::ParamStore::oddFactors()) are tried as divisors of two-word parts.
  bool coprime(const WideInt& num, const WideInt& odd, std::span<const std::uint64_t> candidates);

 private:
  struct Hash {
    std::size_t operator()(WideU128 x) const {
      return static_cast<std::size_t>(
          (static_cast<std::uint64_t>(x) ^
           static_cast<std::uint64_t>(x >> 64) * 0x9e3779b97f4a7c15ULL) *
          0xff51afd7ed558ccdULL);
    }
  };
  /// Bounds on the search, so that a file of many distinct parts costs at most a few 10^6 word
  /// divisions before every further part goes to GMP.
  static constexpr std::size_t kMaxCandidates = 512;
  static constexpr std::size_t kMaxSplits = 4096;

  /// odd = f[0] · f[1] with both below 2^64, or f = {0, 0}: no split was found.
  std::unordered_map<WideU128, std::array<std::uint64_t, 2>, Hash> splits_;
  mpz_class g_;
};

}  // namespace flexhex::core
