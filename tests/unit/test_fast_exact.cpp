// Exact fast paths (#12 item 1): small-dyadic views, the int64 triple product, the 64-bit
// token parser, the compact transition table and the pooled GMP allocator. Each is checked
// against plain mpq arithmetic, on random values and at the int64 / 18-digit boundaries.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "flexhex/core/dyadic.hpp"
#include "flexhex/core/id.hpp"
#include "flexhex/core/memory.hpp"
#include "flexhex/core/rational.hpp"
#include "flexhex/core/transition_table.hpp"

namespace {

using flexhex::core::HalfFaceId;
using flexhex::core::Rational;
using flexhex::core::Rotation;
using flexhex::core::Transition;
using flexhex::core::TransitionTable;
using flexhex::core::Vec3Q;

Rational dyadic(std::int64_t num, int shift) {
  Rational q(mpz_class(static_cast<long>(num)), mpz_class(1) << shift);
  q.canonicalize();
  return q;
}

TEST(SmallDyadic, ReadsOnlyDyadicsBelowTheLimit) {
  std::int64_t n = 0;
  int s = 0;
  ASSERT_TRUE(flexhex::core::readSmallDyadic(dyadic(-3, 5), n, s));
  EXPECT_EQ(n, -3);
  EXPECT_EQ(s, 5);
  ASSERT_TRUE(flexhex::core::readSmallDyadic(Rational(0), n, s));
  EXPECT_EQ(n, 0);
  EXPECT_EQ(s, 0);
  const std::int64_t below = (std::int64_t{1} << 62) - 1;
  ASSERT_TRUE(flexhex::core::readSmallDyadic(Rational(mpz_class(static_cast<long>(below))), n, s));
  EXPECT_EQ(n, below);
  // 2^62 itself, a non-dyadic denominator and a 2^63 denominator all decline.
  EXPECT_FALSE(flexhex::core::readSmallDyadic(Rational(mpz_class(1) << 62), n, s));
  EXPECT_FALSE(flexhex::core::readSmallDyadic(Rational(1, 3), n, s));
  EXPECT_FALSE(flexhex::core::readSmallDyadic(dyadic(1, 63), n, s));
}

TEST(SmallDyadic, CommonShiftDeclinesWhenScalingOverflows) {
  // At shift 40 an integer must stay below 2^22 to keep its numerator below 2^62.
  const Rational a = dyadic(1, 40), b = dyadic(-((std::int64_t{1} << 22) - 1), 0);
  std::array<const Rational*, 2> values{&a, &b};
  std::array<std::int64_t, 2> out{};
  int shift = 0;
  ASSERT_TRUE(flexhex::core::toCommonShift(values, out, shift));
  EXPECT_EQ(shift, 40);
  EXPECT_EQ(out[0], 1);
  EXPECT_EQ(out[1], -(((std::int64_t{1} << 22) - 1) << 40));
  // 2^22 · 2^40 = 2^62: declined, not wrapped.
  const Rational c = dyadic(std::int64_t{1} << 22, 0);
  values = {&a, &c};
  EXPECT_FALSE(flexhex::core::toCommonShift(values, out, shift));
}

TEST(SmallDyadic, TripleProductEqualsMpqOnRandomAndExtremeValues) {
  std::mt19937_64 rng(12);
  for (int iter = 0; iter < 2000; ++iter) {
    // Mostly ~50-bit values (the samples' size), sometimes the full ±(2^63 − 1) range.
    const int bits = iter % 10 == 0 ? 63 : 51;
    std::array<std::array<std::int64_t, 3>, 3> e{};
    std::array<Vec3Q, 3> q;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t k = 0; k < 3; ++k) {
        auto v = static_cast<std::int64_t>(rng() >> (64 - bits));
        if (rng() & 1) v = -v;
        e[i][k] = v;
        q[i][k] = Rational(mpz_class(static_cast<long>(v)));
      }
    }
    const int shift = static_cast<int>(rng() % 190);
    const Rational expected =
        flexhex::core::tripleProduct(q[0], q[1], q[2]) / Rational(mpz_class(1) << shift);
    const Rational got =
        flexhex::core::tripleProductOverPow2(e[0].data(), e[1].data(), e[2].data(), shift);
    ASSERT_EQ(got, expected) << iter;
    // Lowest terms, as GMP would keep it: the denominator is odd-free only if it must be.
    Rational canon = got;
    canon.canonicalize();
    ASSERT_EQ(mpz_cmp(canon.get_den_mpz_t(), got.get_den_mpz_t()), 0);
  }
}

TEST(SmallDyadic, DyadicToRationalIsInLowestTerms) {
  const Rational q = flexhex::core::dyadicToRational(-12, 4);  // -12/16 = -3/4
  EXPECT_EQ(q, Rational(-3, 4));
  EXPECT_EQ(mpz_get_si(q.get_den_mpz_t()), 4);
  EXPECT_EQ(flexhex::core::dyadicToRational(0, 30), Rational(0));
}

/// The slow path's result for a token: mpq_set_str and canonicalize.
Rational viaGmp(const std::string& num, const std::string& den) {
  Rational q;
  mpz_set_str(q.get_num_mpz_t(), num.c_str(), 10);
  mpz_set_str(q.get_den_mpz_t(), den.c_str(), 10);
  q.canonicalize();
  return q;
}

TEST(ParseRationalFastPath, EqualsGmpOnRandomFractionsAndAtThe18DigitBoundary) {
  std::mt19937_64 rng(3);
  for (int iter = 0; iter < 3000; ++iter) {
    const std::uint64_t n = rng() % 1000000000000000000ULL;
    const std::uint64_t d = 1 + rng() % (iter % 2 ? 1000000000000000000ULL : 4096);
    const std::string sign = iter % 3 == 0 ? "-" : "";
    const std::string token = sign + std::to_string(n) + "/" + std::to_string(d);
    const auto q = flexhex::core::parseRational(token);
    ASSERT_TRUE(q) << token;
    ASSERT_EQ(*q, viaGmp(sign + std::to_string(n), std::to_string(d))) << token;
    ASSERT_EQ(
        mpz_cmp(q->get_den_mpz_t(), viaGmp(std::to_string(n), std::to_string(d)).get_den_mpz_t()),
        0);
  }
  // 18 digits (fast path) and 19 or 20 digits (GMP path) give the same kind of value.
  for (const char* t : {"999999999999999999/2", "9999999999999999999/2", "18446744073709551616/4",
                        "-000000000000000000006/4", "0/7", "-0/3"}) {
    const std::string s(t);
    const auto slash = s.find('/');
    const std::string num = s.substr(0, slash), den = s.substr(slash + 1);
    ASSERT_EQ(*flexhex::core::parseRational(s), viaGmp(num, den)) << s;
  }
  flexhex::core::RationalParseError err{};
  EXPECT_FALSE(flexhex::core::parseRational("5/0", &err));
  EXPECT_EQ(err, flexhex::core::RationalParseError::kZeroDenominator);
}

TEST(ParseRationalFastPath, DecimalsEqualTheirExactFraction) {
  EXPECT_EQ(*flexhex::core::parseRational("-0.6311269602086632"),
            viaGmp("-6311269602086632", "10000000000000000"));
  EXPECT_EQ(*flexhex::core::parseRational("7.50"), Rational(15, 2));
  EXPECT_EQ(*flexhex::core::parseRational("123456789012345678"), viaGmp("123456789012345678", "1"));
  // 19 significant digits take the GMP path, with the same result.
  EXPECT_EQ(*flexhex::core::parseRational("0.1234567890123456789"),
            viaGmp("1234567890123456789", "10000000000000000000"));
  EXPECT_EQ(*flexhex::core::parseRational("2.5e-3"), Rational(1, 400));
}

TEST(TransitionTable, StoresRotationsAndSharedTranslationsExactly) {
  TransitionTable<HalfFaceId> table;
  table.assignIdentity(4);
  const HalfFaceId h0 = HalfFaceId::fromIndex(0), h1 = HalfFaceId::fromIndex(1),
                   h2 = HalfFaceId::fromIndex(2), h3 = HalfFaceId::fromIndex(3);
  EXPECT_TRUE(table.isIdentity(h0));
  EXPECT_EQ(table[h0], Transition::identity());
  const Transition t(Rotation::fromIndex(5), Vec3Q(Rational(1, 2), Rational(-3), Rational(0)));
  table.set(h1, t);
  table.set(h2, t);
  table.set(h3, Transition(Rotation::fromIndex(7), Vec3Q(0, 0, 0)));
  EXPECT_EQ(table[h1], t);
  EXPECT_TRUE(table.sameAs(h1, h2));
  EXPECT_FALSE(table.sameAs(h1, h3));
  EXPECT_EQ(table.slot(h1), table.slot(h2));  // one stored copy
  EXPECT_EQ(table.numTranslations(), 2U);     // zero + t's
  EXPECT_TRUE(table.hasZeroTranslation(h3));
  EXPECT_FALSE(table.isIdentity(h3));
  const Vec3Q u(Rational(1, 3), Rational(2), Rational(-5, 7));
  EXPECT_EQ(table.apply(h1, u), t.apply(u));
  EXPECT_TRUE(table.equals(h2, t));
  table.copy(h0, h3);
  EXPECT_EQ(table[h0], table[h3]);
}

/// Exact arithmetic under the pooled allocator, in a child process so that installing it does
/// not change the allocator of the other tests (CoreMemory checks GMP's default). Returns the
/// number of wrong results, or a negative status if the child died.
int pooledArithmeticErrorsInChild() {
  const pid_t pid = ::fork();
  if (pid == 0) {
    flexhex::core::useThrowingGmpAllocator();
    int errors = 0;
    // Telescoping sum of 1/(k(k+1)) = N/(N+1): numbers grow from one limb to two and back
    // (realloc across the pooled sizes), with many frees of pooled blocks in between.
    const long n = 3000;
    Rational sum = 0;
    std::vector<Rational> kept;
    for (long k = 1; k <= n; ++k) {
      sum += Rational(1, k * (k + 1));
      if (k % 3 == 0) kept.push_back(sum);
    }
    errors += sum != Rational(n, n + 1);
    errors += kept[9] != Rational(30, 31);
    // A number growing to ~19000 bits and shrinking back to one limb (malloc <-> pool).
    mpz_class big = 1;
    for (int i = 0; i < 12000; ++i) big = big * 3 + 1;  // (3^(i+2) - 1) / 2
    mpz_class expected;
    mpz_ui_pow_ui(expected.get_mpz_t(), 3, 12001);
    errors += big != (expected - 1) / 2;
    big %= 1000003;
    mpz_class r;
    mpz_powm_ui(r.get_mpz_t(), mpz_class(3).get_mpz_t(), 12001, mpz_class(1000003).get_mpz_t());
    errors += big != ((r - 1 + 1000003) * 500002) % 1000003;  // 500002 = 2^-1 mod 1000003
    _exit(errors);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(PooledGmpAllocator, ArithmeticAndReallocationStayExact) {
  EXPECT_EQ(pooledArithmeticErrorsInChild(), 0);
}

}  // namespace
