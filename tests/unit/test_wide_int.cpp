// core::WideInt and the machine-word volume paths built on it (#12): every operation against
// GMP on random operands of 1..capacity words, the capacity limits (an overflow is reported,
// never wrapped), and mesh::PackedVolume6 / Volume6Sum / parametricVolumeSign against plain
// mpq arithmetic on tets mixing several odd factors, up to the packed form's limits and
// through the rational fallback.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "flexhex/core/wide_int.hpp"
#include "flexhex/mesh/param_store.hpp"
#include "flexhex/mesh/param_volume.hpp"
#include "flexhex/mesh/seamless_map.hpp"

#include "exact_test_support.hpp"

namespace {

using flexhex::core::Rational;
using flexhex::core::TetId;
using flexhex::core::Vec3Q;
using flexhex::core::WideInt;
using flexhex::core::WideU128;
using flexhex::mesh::ParamStore;
using flexhex::mesh::TetParams;

using exact_test::toMpz;

/// A random WideInt of `words` words (built by shifts and adds, themselves checked below).
WideInt randomWide(std::mt19937_64& rng, int words) {
  WideInt w;
  for (int i = 0; i < words; ++i) {
    EXPECT_TRUE(shiftLeft(w, 64, w));
    EXPECT_TRUE(add(w, WideInt::fromU128(rng() | (i == 0 ? 1ULL << 63 : 0), false), w));
  }
  if ((rng() & 1) != 0) {
    EXPECT_TRUE(sub(WideInt(), w, w));
  }
  return w;
}

TEST(WideInt, AgreesWithGmp) {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 2000; ++trial) {
    const int na = 1 + static_cast<int>(rng() % 16), nb = 1 + static_cast<int>(rng() % 16);
    const WideInt a = randomWide(rng, na), b = randomWide(rng, nb);
    const mpz_class za = toMpz(a), zb = toMpz(b);
    ASSERT_EQ(static_cast<int>(mpz_size(za.get_mpz_t())), na);
    WideInt r;
    ASSERT_TRUE(add(a, b, r));
    EXPECT_EQ(toMpz(r), za + zb);
    ASSERT_TRUE(sub(a, b, r));
    EXPECT_EQ(toMpz(r), za - zb);
    ASSERT_TRUE(sub(a, a, r));
    EXPECT_TRUE(r.isZero());
    ASSERT_TRUE(mul(a, b, r));
    EXPECT_EQ(toMpz(r), za * zb);
    EXPECT_EQ(r.sign(), sgn(za * zb));
    const std::uint64_t m = rng() | 1;
    ASSERT_TRUE(mulU64(a, m, r));
    const mpz_class zm(std::to_string(m));
    EXPECT_EQ(toMpz(r), za * zm);
    divExactU64(r, m, r);
    EXPECT_EQ(toMpz(r), za);
    EXPECT_EQ(a.modU64(m), mpz_class(abs(za) % zm).get_ui());
    const int bits = static_cast<int>(rng() % 300);
    ASSERT_TRUE(shiftLeft(a, bits, r));
    EXPECT_EQ(toMpz(r), za << bits);
    EXPECT_EQ(r.trailingZeros(), static_cast<int>(mpz_scan1(toMpz(r).get_mpz_t(), 0)));
    WideInt negA;
    ASSERT_TRUE(sub(WideInt(), a, negA));
    EXPECT_EQ(toMpz(negA), -za);
    EXPECT_TRUE(equalTimesSign(a, -1, negA));
    EXPECT_FALSE(equalTimesSign(a, 1, negA));
    EXPECT_TRUE(equalTimesSign(a, 1, a));
  }
}

TEST(WideInt, ReportsOverflowAtCapacity) {
  std::mt19937_64 rng(7);
  const WideInt full = randomWide(rng, WideInt::kCapacity);  // top bit of the top word set
  WideInt r;
  EXPECT_FALSE(add(full, full, r));  // carries out of the top word
  EXPECT_TRUE(sub(full, full, r));
  EXPECT_FALSE(shiftLeft(full, 1, r));
  EXPECT_TRUE(shiftLeft(randomWide(rng, WideInt::kCapacity - 1), 63, r));
  EXPECT_TRUE(shiftLeft(randomWide(rng, WideInt::kCapacity - 1), 64, r));
  EXPECT_FALSE(shiftLeft(randomWide(rng, WideInt::kCapacity - 1), 65, r));
  EXPECT_FALSE(mulU64(full, 3, r));
  EXPECT_TRUE(mulU64(full, 1, r));
  EXPECT_FALSE(mul(randomWide(rng, 20), randomWide(rng, 13), r));
  // 16 + 16 words with top bits set: 32 words, the capacity exactly.
  const WideInt a = randomWide(rng, 16), b = randomWide(rng, 16);
  ASSERT_TRUE(mul(a, b, r));
  EXPECT_EQ(toMpz(r), toMpz(a) * toMpz(b));
  // The extreme 128-bit words.
  const WideU128 max = ~WideU128(0);
  const WideInt m = WideInt::fromU128(max, true);
  EXPECT_EQ(toMpz(m), -((mpz_class(1) << 128) - 1));
  EXPECT_EQ(toMpz(WideInt::fromTwosComplement(0, std::uint64_t{1} << 63)), -(mpz_class(1) << 127));
  EXPECT_EQ(toMpz(WideInt::fromTwosComplement(~0ULL, ~0ULL)), -1);
}

using exact_test::q;

Rational expectedVolume6(const TetParams& p) {
  const Vec3Q e1 = p[1] - p[0], e2 = p[2] - p[0], e3 = p[3] - p[0];
  return dot(cross(e1, e2), e3);
}

TEST(PackedVolume, AgreesWithRationalsOnMixedOddFactors) {
  std::mt19937_64 rng(2026);
  // Odd factors as in femur-shell0 (44-bit, one per chart) plus a shared prime, so that some
  // volumes have a common odd factor with their denominator (the GMP gcd branch).
  // Products of two (odd parts of 88 bits, GMP fallback values in the store) are what midpoint
  // subdivision makes of them.
  const std::array<mpz_class, 6> odds{
      1,           17592186044399, 13194139533313,
      3 * 1000003, 1000003,        mpz_class(17592186044399) * mpz_class(13194139533313)};
  ParamStore store;
  std::vector<TetParams> tets;
  mpz_class maxNum = 0;
  for (int trial = 0; trial < 600; ++trial) {
    TetParams p;
    const int kind = trial % 6;
    for (auto& corner : p) {
      for (int k = 0; k < 3; ++k) {
        const int bits = kind == 4 ? 126 : kind == 5 ? 60 : kind == 1 ? 128 : 90;
        mpz_class n(static_cast<unsigned long>(rng()));
        n = (n << 64) + static_cast<unsigned long>(rng());
        n >>= (128 - bits);
        if ((rng() & 1) != 0) n = -n;
        const int shift = static_cast<int>(kind == 4 ? rng() % 127 : 30 + rng() % 20);
        const mpz_class& o = kind == 0 ? odds[0] : odds[rng() % odds.size()];
        corner[k] = q(n, (mpz_class(1) << shift) * o);
      }
    }
    if (kind == 3) p[3] = p[2];  // degenerate: volume 0
    if (kind == 5) std::swap(p[0], p[1]);
    tets.push_back(p);
    store.push_back(p);
  }
  flexhex::mesh::PackedVolume6 volume;
  flexhex::mesh::Volume6Sum sum;
  Rational expectedSum = 0;
  int packed = 0;
  for (std::size_t i = 0; i < tets.size(); ++i) {
    const TetId t = TetId::fromIndex(i);
    const Rational expected = expectedVolume6(tets[i]);
    expectedSum += expected;
    if (volume.assign(store, t)) {
      ++packed;
      EXPECT_EQ(volume.toRational(), expected) << "tet " << i;
      EXPECT_EQ(volume.sign(), sgn(expected));
    }
    EXPECT_EQ(flexhex::mesh::parametricVolumeSign(store, t), sgn(expected)) << "tet " << i;
    sum.add(store, t);
  }
  EXPECT_EQ(sum.value(), expectedSum);
  EXPECT_GT(store.fallbackCount(), 500u);  // wide numerators and odd parts: read from limbs
  EXPECT_EQ(packed, 600);
}

TEST(PackedVolume, ReadsGmpFallbackValues) {
  // A numerator of 2^127 and an odd part above 2^64 are GMP fallback values in the store: the
  // words come from their limbs, and the volume, sign and sum are exact.
  const mpz_class one(1);
  const mpz_class wideOdd = (one << 64) + 1;
  TetParams p;
  p[0] = Vec3Q(q(one << 127, 3), 0, q(1, wideOdd));
  p[1] = Vec3Q(q((one << 127) + 1, 3), 0, 0);
  p[2] = Vec3Q(q(one << 127, 3), 1, 0);
  p[3] = Vec3Q(q(one << 127, 3), 0, q(1, 5));
  ParamStore store;
  const TetId t = store.push_back(p);
  ASSERT_EQ(store.fallbackCount(), 4u);  // (2^127 + 1) / 3 reduces to fewer bits
  const Rational expected = expectedVolume6(p);
  flexhex::mesh::PackedVolume6 volume;
  ASSERT_TRUE(volume.assign(store, t));
  EXPECT_EQ(volume.toRational(), expected);
  EXPECT_EQ(flexhex::mesh::parametricVolumeSign(store, t), sgn(expected));
  flexhex::mesh::Volume6Sum sum;
  sum.add(store, t);
  sum.add(store, t);
  EXPECT_EQ(sum.value(), 2 * expected);
}

TEST(PackedVolume, WordCapacityExceededFallsBack) {
  // Twelve distinct 63-bit odd factors make an lcm of ~756 bits; scaled numerators then need
  // ~14 words and the triple product more than the capacity: assign declines, and the sum
  // and sign come from the rational path, still exact.
  std::mt19937_64 rng(5);
  TetParams p;
  for (auto& corner : p)
    for (int k = 0; k < 3; ++k)
      corner[k] = q(mpz_class(static_cast<unsigned long>(rng() >> 2)),
                    mpz_class(std::to_string((rng() >> 1) | 1 | (1ULL << 62))));
  ParamStore store;
  const TetId t = store.push_back(p);
  EXPECT_EQ(store.fallbackCount(), 0u);
  flexhex::mesh::PackedVolume6 volume;
  EXPECT_FALSE(volume.assign(store, t));
  const Rational expected = expectedVolume6(p);
  EXPECT_EQ(flexhex::mesh::parametricVolumeSign(store, t), sgn(expected));
  flexhex::mesh::Volume6Sum sum;
  sum.add(store, t);
  EXPECT_EQ(sum.value(), expected);
}

}  // namespace
