#pragma once
// Shared support for the exact-arithmetic tests (rationals, WideInt, the packed parameter store):
// values are built and compared as GMP numbers, the reference arithmetic.

#include <gmpxx.h>

#include "flexhex/core/rational.hpp"
#include "flexhex/core/wide_int.hpp"

namespace exact_test {

/// num / den in lowest terms.
inline flexhex::core::Rational q(const mpz_class& num, const mpz_class& den) {
  flexhex::core::Rational r(num, den);
  r.canonicalize();
  return r;
}

inline mpz_class toMpz(const flexhex::core::WideInt& w) {
  mpz_class z;
  w.toMpz(z.get_mpz_t());
  return z;
}

}  // namespace exact_test
