#include <gtest/gtest.h>

#include <random>

#include "flexhex/core/transition.hpp"

namespace {

using flexhex::core::Direction;
using flexhex::core::Rational;
using flexhex::core::Rotation;
using flexhex::core::Transition;
using flexhex::core::Vec3Q;

Vec3Q randomPoint(std::mt19937& rng) {
  std::uniform_int_distribution<int> num(-50, 50), den(1, 12);
  Vec3Q p(Rational(num(rng), den(rng)), Rational(num(rng), den(rng)), Rational(num(rng), den(rng)));
  for (int i = 0; i < 3; ++i) p[i].canonicalize();  // mpq_class(n, d) is not canonical by itself
  return p;
}

Transition randomTransition(std::mt19937& rng) {
  std::uniform_int_distribution<int> r(0, Rotation::kCount - 1);
  Vec3Q t = randomPoint(rng);
  for (int i = 0; i < 3; ++i) t[i].canonicalize();
  return Transition(Rotation::fromIndex(r(rng)), t);
}

TEST(Transition, ThenIsApplyingOneAfterTheOther) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    const Transition a = randomTransition(rng), b = randomTransition(rng);
    const Vec3Q u = randomPoint(rng);
    EXPECT_EQ(a.then(b).apply(u), b.apply(a.apply(u)));
    // Vectors see only the rotation.
    const Vec3Q v = randomPoint(rng);
    EXPECT_EQ(a.apply(u + v) - a.apply(u), a.applyVector(v));
  }
}

TEST(Transition, AssociativeWithIdentityAndInverses) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const Transition a = randomTransition(rng), b = randomTransition(rng),
                     c = randomTransition(rng);
    EXPECT_EQ(a.then(b).then(c), a.then(b.then(c)));
    EXPECT_EQ(a.then(Transition::identity()), a);
    EXPECT_EQ(Transition::identity().then(a), a);
    EXPECT_TRUE(a.then(a.inverse()).isIdentity());
    EXPECT_TRUE(a.inverse().then(a).isIdentity());
    EXPECT_EQ(a.inverse().inverse(), a);
    EXPECT_EQ(a.then(b).inverse(), b.inverse().then(a.inverse()));
    const Vec3Q u = randomPoint(rng);
    EXPECT_EQ(a.inverse().apply(a.apply(u)), u);
  }
}

TEST(Transition, EveryRotationMapsDirectionsLikeVectors) {
  for (int r = 0; r < Rotation::kCount; ++r) {
    const Transition t(Rotation::fromIndex(r), Vec3Q(Rational(1, 2), Rational(-3), Rational(7, 4)));
    for (int d = 0; d < 6; ++d) {
      const Direction dir = Direction::fromIndex(d);
      EXPECT_EQ(t.applyVector(dir.vector<Rational>()), t.apply(dir).vector<Rational>());
    }
  }
  EXPECT_FALSE(
      Transition(Rotation::identity(), Vec3Q(Rational(0), Rational(0), Rational(1))).isIdentity());
  EXPECT_TRUE(Transition().isIdentity());
}

}  // namespace
