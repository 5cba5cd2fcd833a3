// Coarsest dyadics in an interval (core/rational_snap.hpp), against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flexhex/core/rational_snap.hpp"

namespace {

using flexhex::core::coarsestDyadicIn;
using flexhex::core::Rational;

Rational q(long n, long d) {
  Rational r(n, d);
  r.canonicalize();
  return r;
}

TEST(CoarsestDyadic, KnownIntervals) {
  EXPECT_EQ(coarsestDyadicIn(0.24, 0.26, 40).value(), q(1, 4));
  EXPECT_EQ(coarsestDyadicIn(0.3, 0.31, 40).value(), q(39, 128));
  EXPECT_EQ(coarsestDyadicIn(-0.31, -0.3, 40).value(), q(-39, 128));
  EXPECT_EQ(coarsestDyadicIn(2.4, 3.7, 40).value(), q(3, 1));
  EXPECT_EQ(coarsestDyadicIn(-1e-9, 1e-9, 40).value(), q(0, 1));
  EXPECT_FALSE(coarsestDyadicIn(0.3, 0.31, 6).has_value());  // needs 2^-7
  // Noise 1e-9 on 45/4 is undone within 1e-7; a value 1e-6 off it is not pulled onto it.
  EXPECT_EQ(coarsestDyadicIn(11.25 + 1e-9 - 1e-7, 11.25 + 1e-9 + 1e-7, 40).value(), q(45, 4));
  EXPECT_NE(coarsestDyadicIn(11.25 + 1e-6 - 1e-7, 11.25 + 1e-6 + 1e-7, 40).value(), q(45, 4));
}

TEST(CoarsestDyadic, MatchesBruteForce) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> x(-50, 50);
  std::uniform_real_distribution<double> width(1e-9, 1e-2);
  for (int trial = 0; trial < 1000; ++trial) {
    const double lo = x(rng), hi = lo + width(rng);
    const Rational d = coarsestDyadicIn(lo, hi, 60).value();
    ASSERT_TRUE(Rational(lo) <= d && d <= Rational(hi));
    const long k = static_cast<long>(mpz_scan1(d.get_den_mpz_t(), 0));  // den = 2^k
    if (k == 0) continue;
    // No multiple of 2^-(k-1) lies in the interval.
    const double m = std::ceil(std::ldexp(lo, static_cast<int>(k - 1)));
    ASSERT_GT(std::ldexp(m, static_cast<int>(1 - k)), hi);
  }
}

}  // namespace
