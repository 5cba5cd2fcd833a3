#include "flexhex/mesh/seamless_map.hpp"

#include <array>
#include <cstdint>

#include "flexhex/core/common_denominator.hpp"
#include "flexhex/core/dyadic.hpp"

namespace flexhex::mesh {
namespace {

/// The volume ×6 of corners n[3c + k] / 2^shift (|n| < 2^62).
Rational dyadicVolume6(const std::array<std::int64_t, 12>& n, int shift) {
  std::array<std::array<std::int64_t, 3>, 3> e{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < 3; ++k) e[i][k] = n[3 * (i + 1) + k] - n[k];
  return core::tripleProductOverPow2(e[0].data(), e[1].data(), e[2].data(), 3 * shift);
}

}  // namespace

Rational parametricVolume6(const SeamlessMap& map, TetId t) {
  return parametricVolume6(map.params, t);
}

Rational parametricVolume6(const ParamStore& params, TetId t) {
  std::array<std::int64_t, 12> n{};
  int shift = 0;
  if (params.smallDyadics(t, n, shift)) return dyadicVolume6(n, shift);
  // The library is single-threaded: the scratch rationals keep their limbs across calls.
  static thread_local TetParams scratch;
  params.load(t, scratch);
  return parametricVolume6(scratch);
}

Rational parametricVolume6(const TetParams& p) {
  // Fast path: all twelve parameters as int64 numerators over one power of two; otherwise
  // integer numerators over their common denominator. Both exact, neither needs a gcd per
  // operation as rational arithmetic does.
  std::array<const Rational*, 12> values{};
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 3; ++k) values[static_cast<std::size_t>(3 * c + k)] = &p[c][k];
  std::array<std::int64_t, 12> n{};
  int shift = 0;
  if (core::toCommonShift(values, n, shift)) return dyadicVolume6(n, shift);
  // The library is single-threaded: the scratch integers are reused across calls.
  static thread_local core::CommonDenominator common;
  static thread_local std::array<mpz_class, 9> e;
  static thread_local mpz_class acc, term, den3;
  common.assign(values);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < 3; ++k)
      mpz_sub(e[3 * i + k].get_mpz_t(), common.num(3 * (i + 1) + k).get_mpz_t(),
              common.num(k).get_mpz_t());
  // (e0 × e1) · e2, component by component.
  acc = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t j = (i + 1) % 3, k = (i + 2) % 3;
    mpz_mul(term.get_mpz_t(), e[j].get_mpz_t(), e[3 + k].get_mpz_t());
    mpz_submul(term.get_mpz_t(), e[k].get_mpz_t(), e[3 + j].get_mpz_t());
    mpz_addmul(acc.get_mpz_t(), term.get_mpz_t(), e[6 + i].get_mpz_t());
  }
  mpz_pow_ui(den3.get_mpz_t(), common.den().get_mpz_t(), 3);
  return core::makeRational(acc, den3);
}

void refreshDoubleParams(SeamlessMap& map) {
  map.paramsD.resize(map.params.size());
  TetParams p;
  for (TetId t : map.params.ids()) {
    map.params.load(t, p);
    for (int c = 0; c < 4; ++c) map.paramsD[t][c] = core::toDouble(p[c]);
  }
}

}  // namespace flexhex::mesh
