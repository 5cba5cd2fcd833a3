#pragma once
/// Exact coprimality of a numerator and an odd denominator part, as the .hexex parser needs it
/// to keep wide values in lowest terms (issue #12). Subdivided files' wide values have odd
/// parts q1 · q2 (· q3 ...) of two to four words, products of odd factors that the file's
/// packed values already use; once such a part is split into word factors (found among the
/// given candidates, and remembered), gcd(n, q1 · q2 · ...) = 1 is decided by one word gcd per
/// factor: every prime factor of the part divides one of them. Other parts take a GMP gcd on
/// read-only views of the words.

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
  /// below 2^64, e.g. mesh::ParamStore::oddFactors()) are tried as divisors of wider parts.
  bool coprime(const WideInt& num, const WideInt& odd, std::span<const std::uint64_t> candidates);

 private:
  static constexpr int kMaxWords = 4;    ///< parts split at most this wide
  static constexpr int kMaxFactors = 8;  ///< and into at most this many word factors
  /// Bounds on the search, so that a file of many distinct parts costs at most a few 10^6 word
  /// divisions before every further part goes to GMP.
  static constexpr std::size_t kMaxCandidates = 512;
  static constexpr std::size_t kMaxSplits = 4096;

  using Key = std::array<std::uint64_t, kMaxWords>;  ///< the part's words, zero-padded
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 0x9e3779b97f4a7c15ULL;
      for (std::uint64_t w : k) h = (h ^ w) * 0xff51afd7ed558ccdULL;
      return static_cast<std::size_t>(h ^ (h >> 32));
    }
  };
  /// The part as a product of word factors; count 0: no split was found.
  struct Split {
    std::array<std::uint64_t, kMaxFactors> factors{};
    int count = 0;
  };
  bool split(const WideInt& odd, std::span<const std::uint64_t> candidates, Split& out);

  std::unordered_map<Key, Split, Hash> splits_;
  WideInt cofactor_;
  mpz_class g_;
};

}  // namespace flexhex::core
