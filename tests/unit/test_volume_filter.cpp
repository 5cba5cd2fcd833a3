// mesh::filteredVolumeSign (#12): the double filter in front of the reader's exact orientation
// check must never give a wrong sign. Checked against the exact rational volume on random tets
// with 44-bit odd factors and 120-bit numerators, on nearly flat tets (a corner moved off the
// plane of the others by 2^-k, k up to 200: the filter must decline, not guess), on flat tets
// (volume 0: always declined) and on tets with pool values.
#include <gtest/gtest.h>

#include <random>

#include "flexhex/mesh/param_store.hpp"
#include "flexhex/mesh/param_volume.hpp"
#include "flexhex/mesh/seamless_map.hpp"

namespace {

using flexhex::core::Rational;
using flexhex::core::TetId;
using flexhex::mesh::filteredVolumeSign;
using flexhex::mesh::kSignUnknown;
using flexhex::mesh::parametricVolume6;
using flexhex::mesh::ParamStore;
using flexhex::mesh::TetParams;

Rational randomValue(std::mt19937_64& rng) {
  static const mpz_class odds[] = {1, 3, mpz_class("17592186044399"), mpz_class("17592186044423")};
  mpz_class num = (mpz_class(rng()) << 56) + mpz_class(rng() >> 8);
  if (rng() % 2) num = -num;
  Rational q(num, (mpz_class(1) << static_cast<unsigned>(rng() % 60 + 40)) * odds[rng() % 4]);
  q.canonicalize();
  return q;
}

TEST(VolumeFilter, NeverContradictsTheExactSign) {
  std::mt19937_64 rng(3);
  ParamStore store;
  int decided = 0, declined = 0, nearlyFlat = 0;
  for (int rep = 0; rep < 3000; ++rep) {
    TetParams p;
    for (auto& c : p)
      for (int k = 0; k < 3; ++k) c[k] = randomValue(rng);
    const int kind = rep % 3;
    if (kind >= 1) {
      // Corner 3 on the plane of corners 0..2 (an affine combination), then, for kind 2, moved
      // off it by ±2^-k along z.
      const Rational a = Rational(static_cast<long>(rng() % 7) - 3, 5);
      const Rational b = Rational(static_cast<long>(rng() % 9) - 4, 7);
      for (int k = 0; k < 3; ++k)
        p[3][k] = p[0][k] + a * (p[1][k] - p[0][k]) + b * (p[2][k] - p[0][k]);
      if (kind == 2) {
        Rational d(1, mpz_class(1) << static_cast<unsigned>(rng() % 200));
        if (rng() % 2) d = -d;
        p[3][2] += d;
        ++nearlyFlat;
      }
    }
    const TetId t = store.push_back(p);
    const int exact = sgn(parametricVolume6(p));
    const int filtered = filteredVolumeSign(store, t);
    if (filtered == kSignUnknown) {
      ++declined;
    } else {
      ++decided;
      ASSERT_EQ(filtered, exact) << "tet " << rep;
    }
    if (exact == 0) {
      EXPECT_EQ(filtered, kSignUnknown) << "tet " << rep;
    }
    EXPECT_EQ(flexhex::mesh::parametricVolumeSign(store, t), exact) << "tet " << rep;
  }
  EXPECT_GT(decided, 900);    // nearly all random tets
  EXPECT_GT(declined, 1000);  // the flat ones and the flattest of the others
  EXPECT_EQ(nearlyFlat, 1000);
}

TEST(VolumeFilter, ReadsPoolValues) {
  // Wide numerators and two-word odd parts (in the pool), at volume 1, 2^-150 (decidable: the
  // z coordinates are exact) and zero (declined).
  const mpz_class one(1);
  const mpz_class odd = mpz_class("17592186044399") * mpz_class("17592186044423");
  for (int k : {0, 150, 400}) {
    ParamStore store;
    TetParams p;
    const Rational big((one << 200) + 1, odd << 100);  // ~2^12, in the pool
    const Rational eps(1, one << static_cast<unsigned>(k));
    p[0] = {big, big, 0};
    p[1] = {big + 1, big, 0};
    p[2] = {big, big + 1, 0};
    p[3] = {big, big, k == 400 ? Rational(0) : eps};
    const TetId t = store.push_back(p);
    ASSERT_GE(store.fallbackCount(), 8u);
    const int exact = sgn(parametricVolume6(p));
    const int filtered = filteredVolumeSign(store, t);
    if (k == 0) {
      EXPECT_EQ(filtered, 1);
    }
    if (filtered != kSignUnknown) {
      EXPECT_EQ(filtered, exact) << k;
    }
    if (k == 400) {
      EXPECT_EQ(filtered, kSignUnknown);  // zero volume
    }
    EXPECT_EQ(flexhex::mesh::parametricVolumeSign(store, t), exact) << k;
  }
}

}  // namespace
