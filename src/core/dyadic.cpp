#include "flexhex/core/dyadic.hpp"

#include <algorithm>

namespace flexhex::core {
namespace {

static_assert(GMP_NUMB_BITS == 64, "the fast paths read 64-bit limbs");

__extension__ using Int128 = __int128;
__extension__ using UInt128 = unsigned __int128;

void setInt128(mpz_t z, Int128 v) {
  const bool negative = v < 0;
  const UInt128 u = negative ? UInt128(0) - static_cast<UInt128>(v) : static_cast<UInt128>(v);
  mpz_set_ui(z, static_cast<unsigned long>(u >> 64));
  mpz_mul_2exp(z, z, 64);
  mpz_add_ui(z, z, static_cast<unsigned long>(u));
  if (negative) mpz_neg(z, z);
}

/// z / 2^shift in lowest terms.
Rational overPow2(mpz_srcptr z, int shift) {
  Rational q;
  if (mpz_sgn(z) == 0) return q;
  const auto k = std::min<mp_bitcnt_t>(mpz_scan1(z, 0), static_cast<mp_bitcnt_t>(shift));
  mpz_tdiv_q_2exp(q.get_num_mpz_t(), z, k);
  mpz_set_ui(q.get_den_mpz_t(), 1);
  mpz_mul_2exp(q.get_den_mpz_t(), q.get_den_mpz_t(), static_cast<mp_bitcnt_t>(shift) - k);
  return q;
}

}  // namespace

bool readSmallDyadic(const Rational& q, std::int64_t& num, int& shift) {
  const mpz_srcptr n = q.get_num_mpz_t();
  const mpz_srcptr d = q.get_den_mpz_t();
  if (mpz_size(d) != 1 || mpz_size(n) > 1) return false;
  const mp_limb_t dl = mpz_getlimbn(d, 0);
  if ((dl & (dl - 1)) != 0) return false;
  const int s = __builtin_ctzll(dl);
  if (s > 62) return false;
  const mp_limb_t nl = mpz_size(n) == 0 ? 0 : mpz_getlimbn(n, 0);
  if (nl >= static_cast<mp_limb_t>(kDyadicLimit)) return false;
  num = mpz_sgn(n) < 0 ? -static_cast<std::int64_t>(nl) : static_cast<std::int64_t>(nl);
  shift = s;
  return true;
}

bool toCommonShift(std::span<const Rational* const> values, std::span<std::int64_t> out,
                   int& shift) {
  int shifts[64];
  if (values.size() > 64 || out.size() < values.size()) return false;
  int common = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!readSmallDyadic(*values[i], out[i], shifts[i])) return false;
    common = std::max(common, shifts[i]);
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    const int up = common - shifts[i];
    if (up == 0) continue;
    const std::int64_t n = out[i];
    const std::uint64_t mag =
        n < 0 ? 0 - static_cast<std::uint64_t>(n) : static_cast<std::uint64_t>(n);
    if ((mag >> (62 - up)) != 0) return false;  // mag · 2^up would reach 2^62
    out[i] = n < 0 ? -static_cast<std::int64_t>(mag << up) : static_cast<std::int64_t>(mag << up);
  }
  shift = common;
  return true;
}

Rational dyadicToRational(std::int64_t num, int shift) {
  mpz_class z(static_cast<long>(num));
  return overPow2(z.get_mpz_t(), shift);
}

Rational tripleProductOverPow2(const std::int64_t* a, const std::int64_t* b, const std::int64_t* c,
                               int shift) {
  // (a × b)_i are differences of two products below 2^126: below 2^127, exact in __int128.
  const Int128 x = Int128(a[1]) * b[2] - Int128(a[2]) * b[1];
  const Int128 y = Int128(a[2]) * b[0] - Int128(a[0]) * b[2];
  const Int128 z = Int128(a[0]) * b[1] - Int128(a[1]) * b[0];
  // The dot product needs up to ~192 bits: two GMP integers reused across calls (the library
  // is single-threaded), so no allocation after the first call.
  static thread_local mpz_class acc, term;
  setInt128(acc.get_mpz_t(), x);
  mpz_mul_si(acc.get_mpz_t(), acc.get_mpz_t(), static_cast<long>(c[0]));
  setInt128(term.get_mpz_t(), y);
  mpz_mul_si(term.get_mpz_t(), term.get_mpz_t(), static_cast<long>(c[1]));
  mpz_add(acc.get_mpz_t(), acc.get_mpz_t(), term.get_mpz_t());
  setInt128(term.get_mpz_t(), z);
  mpz_mul_si(term.get_mpz_t(), term.get_mpz_t(), static_cast<long>(c[2]));
  mpz_add(acc.get_mpz_t(), acc.get_mpz_t(), term.get_mpz_t());
  return overPow2(acc.get_mpz_t(), shift);
}

}  // namespace flexhex::core
