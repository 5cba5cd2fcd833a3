#include "flexhex/core/rational_snap.hpp"

#include <cmath>

#include "flexhex/core/error.hpp"

namespace flexhex::core {

std::optional<Rational> coarsestDyadicIn(double lo, double hi, int maxBits) {
  require(std::isfinite(lo) && std::isfinite(hi) && lo <= hi && maxBits >= 0 && maxBits <= 900,
          "coarsestDyadicIn: bad interval");
  if (lo <= 0 && hi >= 0) return Rational(0);
  const bool negative = hi < 0;
  const double a = negative ? -hi : lo, b = negative ? -lo : hi;
  for (int k = 0; k <= maxBits; ++k) {
    // Scaling by 2^k is exact, so is ceil: m / 2^k is the smallest multiple of 2^−k >= a.
    const double m = std::ceil(std::ldexp(a, k));
    if (std::ldexp(m, -k) > b) continue;
    mpz_class den(1);
    den <<= static_cast<mp_bitcnt_t>(k);
    Rational q{mpz_class(m), den};
    q.canonicalize();
    if (negative) q = -q;
    return q;
  }
  return std::nullopt;
}

}  // namespace flexhex::core
