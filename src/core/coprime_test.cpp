#include "flexhex/core/coprime_test.hpp"

#include <algorithm>
#include <numeric>

namespace flexhex::core {

bool CoprimeTest::split(const WideInt& odd, std::span<const std::uint64_t> candidates, Split& out) {
  out.count = 0;
  cofactor_ = odd;
  const std::size_t n = std::min(candidates.size(), kMaxCandidates);
  // A candidate that does not divide the cofactor does not divide it after a division either,
  // so one pass over the candidates (each used while it divides) finds every split they give.
  for (std::size_t i = 0; i < n && cofactor_.size() > 1; ++i) {
    const std::uint64_t c = candidates[i];
    if (c <= 1) continue;
    while (cofactor_.size() > 1 && cofactor_.modU64(c) == 0) {
      if (out.count == kMaxFactors - 1) return false;  // the cofactor needs the last slot
      out.factors[static_cast<std::size_t>(out.count++)] = c;
      divExactU64(cofactor_, c, cofactor_);
    }
  }
  if (cofactor_.size() != 1) return false;
  out.factors[static_cast<std::size_t>(out.count++)] = cofactor_.word(0);
  return true;
}

bool CoprimeTest::coprime(const WideInt& num, const WideInt& odd,
                          std::span<const std::uint64_t> candidates) {
  if (odd.size() == 1) {
    const std::uint64_t o = odd.word(0);
    return o == 1 || std::gcd(num.modU64(o), o) == 1;
  }
  if (odd.size() <= kMaxWords) {
    Key key{};
    std::copy(odd.words().begin(), odd.words().end(), key.begin());
    auto it = splits_.find(key);
    if (it == splits_.end() && splits_.size() < kMaxSplits) {
      Split s;
      if (!split(odd, candidates, s)) s.count = 0;
      it = splits_.emplace(key, s).first;
    }
    if (it != splits_.end() && it->second.count > 0) {
      // Every prime factor of odd divides one of the factors.
      for (int k = 0; k < it->second.count; ++k) {
        const std::uint64_t f = it->second.factors[static_cast<std::size_t>(k)];
        if (f != 1 && std::gcd(num.modU64(f), f) != 1) return false;
      }
      return true;
    }
  }
  // Read-only GMP views of the words (no copy, no allocation), gcd into a reused integer.
  static_assert(sizeof(mp_limb_t) == sizeof(std::uint64_t));
  mpz_t a, b;
  const std::span<const std::uint64_t> nw = num.words(), dw = odd.words();
  mpz_roinit_n(a, reinterpret_cast<const mp_limb_t*>(nw.data()), static_cast<mp_size_t>(nw.size()));
  mpz_roinit_n(b, reinterpret_cast<const mp_limb_t*>(dw.data()), static_cast<mp_size_t>(dw.size()));
  mpz_gcd(g_.get_mpz_t(), a, b);
  return mpz_cmp_ui(g_.get_mpz_t(), 1) == 0;
}

}  // namespace flexhex::core
