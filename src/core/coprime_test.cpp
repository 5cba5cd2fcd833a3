#include "flexhex/core/coprime_test.hpp"

#include <algorithm>
#include <numeric>

namespace flexhex::core {

bool CoprimeTest::coprime(const WideInt& num, const WideInt& odd,
                          std::span<const std::uint64_t> candidates) {
  if (odd.size() == 1) {
    const std::uint64_t o = odd.word(0);
    return o == 1 || std::gcd(num.modU64(o), o) == 1;
  }
  if (odd.size() == 2) {
    const WideU128 o = static_cast<WideU128>(odd.word(1)) << 64 | odd.word(0);
    auto it = splits_.find(o);
    if (it == splits_.end() && splits_.size() < kMaxSplits) {
      std::array<std::uint64_t, 2> f{0, 0};
      const std::size_t n = std::min(candidates.size(), kMaxCandidates);
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t c = candidates[i];
        if (c > 1 && o % c == 0 && ((o / c) >> 64) == 0) {
          f = {c, static_cast<std::uint64_t>(o / c)};
          break;
        }
      }
      it = splits_.emplace(o, f).first;
    }
    if (it != splits_.end() && it->second[0] != 0) {
      // Every prime factor of o divides f[0] or f[1].
      for (const std::uint64_t f : it->second)
        if (std::gcd(num.modU64(f), f) != 1) return false;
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
