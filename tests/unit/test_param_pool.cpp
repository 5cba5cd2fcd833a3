// Values past the packed form (#12): mesh::ParamStore keeps them as words in a pool and the
// .hexex parser reads wide `n/d` tokens straight into it (core::WideInt::setDecimal,
// shiftRight). Checked against GMP at the limits: word and capacity boundaries of the digit
// reader, shifts past the top word, tokens of 39 to 288 digits with one- and two-word odd parts,
// tokens not in lowest terms, the 289-digit limit, and the pool's reuse and counts.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "flexhex/core/coprime_test.hpp"
#include "flexhex/core/rational.hpp"
#include "flexhex/core/wide_int.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/mesh/param_store.hpp"
#include "flexhex/mesh/seamless_map.hpp"

#include "exact_test_support.hpp"

namespace {

using flexhex::core::Rational;
using flexhex::core::TetId;
using flexhex::core::WideInt;
using flexhex::mesh::ParamStore;
using flexhex::mesh::TetParams;

using exact_test::toMpz;

std::string randomDigits(std::mt19937_64& rng, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += static_cast<char>('0' + rng() % 10);
  return s;
}

TEST(WidePool, SetDecimalAgreesWithGmp) {
  std::mt19937_64 rng(12);
  WideInt w;
  for (std::size_t n : {1u, 18u, 19u, 20u, 38u, 39u, 40u, 57u, 95u, 288u, 300u, 616u}) {
    for (int rep = 0; rep < 20; ++rep) {
      const std::string s = randomDigits(rng, n);
      ASSERT_TRUE(w.setDecimal(s)) << s;
      EXPECT_EQ(toMpz(w), mpz_class(s, 10)) << s;
    }
  }
  // 2^2048 − 1 (617 digits) is the capacity; 2^2048 is past it.
  const mpz_class top = (mpz_class(1) << 2048) - 1;
  ASSERT_TRUE(w.setDecimal(top.get_str()));
  EXPECT_EQ(toMpz(w), top);
  EXPECT_FALSE(w.setDecimal(mpz_class(top + 1).get_str()));
  EXPECT_FALSE(w.setDecimal(std::string(700, '9')));
  EXPECT_FALSE(w.setDecimal(""));
  EXPECT_FALSE(w.setDecimal("12a4"));
  ASSERT_TRUE(w.setDecimal(std::string(50, '0')));
  EXPECT_TRUE(w.isZero());
}

TEST(WidePool, ShiftRightAgreesWithGmp) {
  std::mt19937_64 rng(5);
  WideInt w, out;
  for (int rep = 0; rep < 400; ++rep) {
    const std::string s = randomDigits(rng, 1 + rng() % 200);
    ASSERT_TRUE(w.setDecimal(s));
    const bool negative = rng() % 2 == 0;
    mpz_class z(s, 10);
    if (negative) {
      ASSERT_TRUE(w.setWords(w.words(), true));
      z = -z;
    }
    const int bits = static_cast<int>(rng() % 720);
    shiftRight(w, bits, out);
    mpz_class expected;
    mpz_tdiv_q_2exp(expected.get_mpz_t(), z.get_mpz_t(), static_cast<mp_bitcnt_t>(bits));
    EXPECT_EQ(toMpz(out), expected) << s << " >> " << bits;
    shiftRight(w, bits, w);  // in place
    EXPECT_EQ(toMpz(w), expected) << s << " >> " << bits << " in place";
  }
}

using exact_test::q;

/// A unit tet translated by `value` along x, the corners' x spelled `token` (corner 1: value + 1).
std::string oneTet(const std::string& token, const Rational& value) {
  const std::string x1 = Rational(value + 1).get_str();
  return "4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1\n0 1 2 3 " + token + " 0 0 " + x1 + " 0 0 " + token +
         " 1 0 " + token + " 0 1\n";
}

TEST(WidePool, WideTokensSameAsTheRationalParser) {
  const mpz_class one(1);
  const mpz_class q1("17592186044399"), q2("17592186044423");  // 44-bit primes
  const mpz_class three(3);
  std::vector<std::pair<std::string, Rational>> cases;
  const auto add = [&](const mpz_class& n, const mpz_class& d, const mpz_class& k) {
    const mpz_class nk = n * k, dk = d * k;
    cases.emplace_back(nk.get_str() + "/" + dk.get_str(), q(nk, dk));
  };
  std::mt19937_64 rng(7);
  for (int rep = 0; rep < 12; ++rep) {
    const mpz_class n("1" + randomDigits(rng, 39 + rng() % 30), 10);
    add(n, (one << 43) * q1 * q2, 1);           // two-word odd part (a subdivision midpoint)
    add(-n, (one << 43) * q1, 1);               // wide numerator, one-word odd part
    add(n, (one << 43) * q1 * q2, 3);           // not in lowest terms (3): parseRational reads it
    add(n, (one << 140) * q1 * q2 * q1, 4);     // power above 127, three-word odd part
    add(n * 2, (one << 20) * q1 * q2, 2 * q1);  // common factors 2·2·q1
  }
  add(mpz_class(std::string(288, '9')), (one << 5) * q1 * q2, 1);  // 288 digits: the limit
  add(mpz_class("1" + std::string(288, '0')), q1 * q2, 1);         // 289 digits: parseRational
  add((one << 127) + 1, (one << 64) + 1, 1);                       // just past both limits
  add((one << 126) - 1, q1 * q2, 1);  // packed numerator, two-word odd part
  cases.emplace_back("-" + std::string(45, '0') + "/7", Rational(0));  // zero, wide spelling
  cases.emplace_back("+" + mpz_class((one << 200) + 1).get_str(),
                     q((one << 200) + 1, 1));  // wide integer
  cases.emplace_back(mpz_class((one << 200) * 5).get_str() + "/" + mpz_class(one << 130).get_str(),
                     q((one << 200) * 5, one << 130));  // reduces to 5 · 2^70: packed
  for (const auto& [token, value] : cases) {
    const flexhex::mesh::SeamlessMap map =
        flexhex::io::parseHexex(oneTet(token, value), "wide.hexex");
    TetParams p;
    p[0] = {value, 0, 0};
    p[1] = {value + 1, 0, 0};
    p[2] = {value, 1, 0};
    p[3] = {value, 0, 1};
    ParamStore expected;
    expected.push_back(p);
    EXPECT_EQ(map.params.value(TetId(0), 0, 0), value) << token;
    EXPECT_TRUE(map.params == expected) << token;
    EXPECT_EQ(map.params.fallbackCount(), expected.fallbackCount()) << token;
    EXPECT_TRUE(map.params.sameCorner(TetId(0), 0, TetId(0), 0));
    EXPECT_TRUE(map.exactSyntax);
  }
}

TEST(WidePool, CoprimeTestAgreesWithGmp) {
  // Odd parts of one word, two words split by a candidate (with and without a common factor
  // with the numerator), two words with no candidate (GMP), three words (GMP).
  std::mt19937_64 rng(9);
  const std::vector<std::uint64_t> candidates{1, 3, 17592186044399ULL, 17592186044423ULL,
                                              (std::uint64_t{1} << 63) - 25};
  flexhex::core::CoprimeTest test;
  WideInt num, odd;
  int checked = 0, common = 0;
  for (int rep = 0; rep < 3000; ++rep) {
    mpz_class o(1);
    const int parts = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < parts; ++k) {
      const std::uint64_t c = rng() % 4 == 0 ? ((rng() >> 20) | 1) : candidates[1 + rng() % 4];
      o *= mpz_class(std::to_string(c), 10);
    }
    mpz_class n(randomDigits(rng, 1 + rng() % 60), 10);
    n = n * 2 + 1;
    if (rng() % 3 == 0) n *= mpz_class(std::to_string(candidates[1 + rng() % 4]), 10);
    ASSERT_TRUE(num.setDecimal(n.get_str()));
    ASSERT_TRUE(odd.setDecimal(o.get_str()));
    mpz_class g;
    mpz_gcd(g.get_mpz_t(), n.get_mpz_t(), o.get_mpz_t());
    const bool expected = g == 1;
    EXPECT_EQ(test.coprime(num, odd, candidates), expected) << n << " / " << o;
    EXPECT_EQ(test.coprime(num, odd, candidates), expected) << n << " / " << o << " (cached)";
    EXPECT_EQ(test.coprime(num, odd, {}), expected) << n << " / " << o << " (no candidates)";
    ++checked;
    common += expected ? 0 : 1;
  }
  EXPECT_GT(common, 300);
  EXPECT_LT(common, 2700);
}

TEST(WidePool, EntriesAreReusedAndCounted) {
  const mpz_class one(1);
  const Rational narrow = q((one << 130) + 1, 3);
  const Rational wider = q((one << 400) + 7, ((one << 90) + 1) * 5);
  ParamStore store;
  TetParams p{};
  const TetId t = store.push_back(p);
  const TetId u = store.push_back(p);
  EXPECT_EQ(store.fallbackCount(), 0u);
  store.set(t, 1, 2, wider);
  EXPECT_EQ(store.fallbackCount(), 1u);
  EXPECT_EQ(store.value(t, 1, 2), wider);
  store.set(t, 1, 2, narrow);  // fits the old entry
  EXPECT_EQ(store.fallbackCount(), 1u);
  EXPECT_EQ(store.value(t, 1, 2), narrow);
  store.set(t, 1, 2, wider);  // no longer fits it: a new entry
  EXPECT_EQ(store.value(t, 1, 2), wider);
  EXPECT_EQ(store.fallbackCount(), 1u);
  store.set(u, 1, 2, -wider);
  EXPECT_EQ(store.fallbackCount(), 2u);
  EXPECT_FALSE(store.sameCorner(t, 1, u, 1));  // sign differs
  store.set(u, 1, 2, wider);
  EXPECT_TRUE(store.sameCorner(t, 1, u, 1));
  store.set(u, 1, 2, Rational(1, 3));  // packed again
  EXPECT_EQ(store.fallbackCount(), 1u);
  EXPECT_FALSE(store.sameCorner(t, 1, u, 1));
  EXPECT_EQ(store.value(u, 1, 2), Rational(1, 3));
  EXPECT_EQ(store.value(t, 1, 2), wider);
  store.resize(1);  // u had none left
  EXPECT_EQ(store.fallbackCount(), 1u);
  store.resize(0);
  EXPECT_EQ(store.fallbackCount(), 0u);
}

}  // namespace
