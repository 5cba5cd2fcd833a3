// mesh::ParamStore (#12): packed exact parameters read back exactly, at the limits of the packed
// form (127-bit numerators, 2^126 powers, 64-bit odd factors) and through the GMP fallback, and
// its int64 view and volume agree with plain mpq arithmetic.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>

#include "flexhex/mesh/param_store.hpp"
#include "flexhex/mesh/seamless_map.hpp"

#include "exact_test_support.hpp"

namespace {

using flexhex::core::Rational;
using flexhex::core::TetId;
using flexhex::core::Vec3Q;
using flexhex::mesh::ParamStore;
using flexhex::mesh::TetParams;

using exact_test::q;

/// Values on both sides of every limit of the packed form.
std::array<Rational, 12> edgeValues() {
  const mpz_class one(1);
  return {q(0, 1),
          q(-(one << 126) + 1, 1),                       // largest packed magnitude
          q(one << 127, 3),                              // numerator too wide: fallback
          q(-5, one << 127),                             // largest power of two packed
          q(7, one << 128),                              // power too large: fallback
          q(1, (one << 64) + 1),                         // odd factor above 2^64: fallback
          q(3, (one << 64) - 1),                         // the largest odd factor packed
          q(-(one << 100) - 1, (one << 100) * 1000003),  // power and odd factor, 2 words
          q(9, (one << 126) * 1000003),                  // denominator of 147 bits
          q(-1, 1000003),                                // the same odd factor again
          q(mpz_class("123456789012345678901234567"), mpz_class(1) << 43),
          q(-11, 3)};
}

TetParams asTet(const std::array<Rational, 12>& v) {
  TetParams p;
  for (std::size_t i = 0; i < 12; ++i) p[i / 3][i % 3] = v[i];
  return p;
}

TEST(ParamStore, ReadsBackEveryValueExactly) {
  ParamStore store;
  const TetParams p = asTet(edgeValues());
  const TetId t = store.push_back(p);
  EXPECT_EQ(store.size(), 1u);
  EXPECT_EQ(store[t], p);
  EXPECT_EQ(store.fallbackCount(), 3u);  // the three values past a limit
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(store.corner(t, c), p[c]);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(store.value(t, c, k), p[c][k]);
  }
  // Reloading into rationals that hold other values overwrites them completely.
  TetParams reused = asTet({});
  for (auto& corner : reused)
    for (int k = 0; k < 3; ++k) corner[k] = q(mpz_class(1) << 300, 7);
  store.load(t, reused);
  EXPECT_EQ(reused, p);
}

TEST(ParamStore, SetsReplaceValuesAndCompareByValue) {
  ParamStore a, b;
  const TetParams p = asTet(edgeValues());
  a.push_back(TetParams{});
  a.push_back(p);
  // b learns its odd factors in another order, so its table indices differ from a's.
  b.push_back(asTet({q(1, 1000003 * 2), q(1, 5)}));
  b.push_back(p);
  EXPECT_NE(a, b);
  b.set(TetId(0), TetParams{});
  EXPECT_EQ(a, b);
  // A fallback value replaced by a packed one and back.
  a.set(TetId(1), 0, 2, Rational(1, 2));
  EXPECT_NE(a, b);
  EXPECT_EQ(a.value(TetId(1), 0, 2), Rational(1, 2));
  a.set(TetId(1), 0, 2, p[0][2]);
  EXPECT_EQ(a, b);
  a.update(TetId(1), [](TetParams& x) { x[3][0] += 1; });
  EXPECT_EQ(a.value(TetId(1), 3, 0), p[3][0] + 1);
  a.resize(1);
  EXPECT_EQ(a.size(), 1u);
  EXPECT_EQ(a[TetId(0)], TetParams{});
}

TEST(ParamStore, DyadicViewAndVolumeMatchRationalArithmetic) {
  std::mt19937_64 rng(7);
  ParamStore store;
  for (int trial = 0; trial < 400; ++trial) {
    TetParams p;
    const int kind = trial % 4;  // small dyadics, near 2^62, an odd factor, wide numerators
    for (auto& corner : p) {
      for (int k = 0; k < 3; ++k) {
        const auto bits = kind == 1 ? 62 : kind == 3 ? 100 : 50;
        mpz_class n(static_cast<unsigned long>(rng() >> 1));
        n = (n << 40) + static_cast<unsigned long>(rng() >> 20);
        n >>= (104 - bits);
        if ((rng() & 1) != 0) n = -n;
        const int shift = static_cast<int>(kind == 0 ? 40 + rng() % 6 : rng() % 60);
        const mpz_class pow2 = mpz_class(1) << shift;
        corner[k] = q(n, kind == 2 ? mpz_class(pow2 * 17592186044399) : pow2);
      }
    }
    const TetId t = store.push_back(p);
    ASSERT_EQ(store[t], p);
    std::array<std::int64_t, 12> n{};
    int shift = 0;
    if (store.smallDyadics(t, n, shift)) {
      for (std::size_t i = 0; i < 12; ++i)
        EXPECT_EQ(q(n[i], mpz_class(1) << shift), p[i / 3][i % 3]);
    } else {
      EXPECT_NE(kind, 0);  // 50-bit numerators over 2^40..2^45 always fit
    }
    const Vec3Q e1 = p[1] - p[0], e2 = p[2] - p[0], e3 = p[3] - p[0];
    const Rational expected = dot(cross(e1, e2), e3);
    EXPECT_EQ(flexhex::mesh::parametricVolume6(store, t), expected) << "trial " << trial;
  }
}

}  // namespace
