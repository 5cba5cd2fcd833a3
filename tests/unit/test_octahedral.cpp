#include <gtest/gtest.h>

#include <set>

#include "flexhex/core/octahedral.hpp"
#include "flexhex/core/rational.hpp"

using flexhex::core::Axis;
using flexhex::core::Direction;
using flexhex::core::IntMatrix3;
using flexhex::core::Rational;
using flexhex::core::Rotation;
using flexhex::core::Vec3;
using flexhex::core::Vec3Q;

namespace {

IntMatrix3 multiply(const IntMatrix3& a, const IntMatrix3& b) {
  IntMatrix3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

int det(const IntMatrix3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

}  // namespace

TEST(Octahedral, HasTwentyFourDistinctProperRotations) {
  std::set<IntMatrix3> seen;
  for (int i = 0; i < Rotation::kCount; ++i) {
    const IntMatrix3& m = Rotation::fromIndex(i).matrix();
    EXPECT_EQ(det(m), 1);
    // Signed permutation: exactly one ±1 per row and column.
    for (int r = 0; r < 3; ++r) {
      int nonzeroRow = 0, nonzeroCol = 0;
      for (int c = 0; c < 3; ++c) {
        nonzeroRow += m[r][c] != 0;
        nonzeroCol += m[c][r] != 0;
        EXPECT_LE(std::abs(m[r][c]), 1);
      }
      EXPECT_EQ(nonzeroRow, 1);
      EXPECT_EQ(nonzeroCol, 1);
    }
    seen.insert(m);
  }
  EXPECT_EQ(seen.size(), 24u);
  EXPECT_TRUE(Rotation::identity().isIdentity());
  EXPECT_EQ(Rotation::identity().matrix(), (IntMatrix3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}));
}

TEST(Octahedral, CompositionMatchesMatrixProductAndIsClosed) {
  for (int a = 0; a < 24; ++a) {
    for (int b = 0; b < 24; ++b) {
      const Rotation ra = Rotation::fromIndex(a), rb = Rotation::fromIndex(b);
      // a.then(b) applies a first: matrix B·A.
      EXPECT_EQ(ra.then(rb).matrix(), multiply(rb.matrix(), ra.matrix()));
      const auto found = Rotation::fromMatrix(multiply(rb.matrix(), ra.matrix()));
      ASSERT_TRUE(found.has_value());
      EXPECT_EQ(*found, ra.then(rb));
    }
  }
}

TEST(Octahedral, AssociativityIdentityInverse) {
  for (int a = 0; a < 24; ++a) {
    const Rotation ra = Rotation::fromIndex(a);
    EXPECT_EQ(ra.then(Rotation::identity()), ra);
    EXPECT_EQ(Rotation::identity().then(ra), ra);
    EXPECT_TRUE(ra.then(ra.inverse()).isIdentity());
    EXPECT_TRUE(ra.inverse().then(ra).isIdentity());
    EXPECT_EQ(ra.inverse().inverse(), ra);
    for (int b = 0; b < 24; ++b)
      for (int c = 0; c < 24; ++c) {
        const Rotation rb = Rotation::fromIndex(b), rc = Rotation::fromIndex(c);
        EXPECT_EQ(ra.then(rb).then(rc), ra.then(rb.then(rc)));
      }
  }
}

TEST(Octahedral, ActionOnDirectionsAgreesWithActionOnVectors) {
  for (int a = 0; a < 24; ++a) {
    const Rotation r = Rotation::fromIndex(a);
    std::set<int> images;
    for (int d = 0; d < 6; ++d) {
      const Direction dir = Direction::fromIndex(d);
      const Direction img = r.apply(dir);
      images.insert(img.index());
      EXPECT_EQ(r.apply(dir.vector<int>()), img.vector<int>());
      EXPECT_EQ(r.apply(dir.opposite()), img.opposite());
      for (int b = 0; b < 24; ++b) {
        const Rotation s = Rotation::fromIndex(b);
        EXPECT_EQ(r.then(s).apply(dir), s.apply(r.apply(dir)));
      }
    }
    EXPECT_EQ(images.size(), 6u);  // a permutation of the six directions
  }
}

TEST(Octahedral, ExactVectorsAndLinearity) {
  const Vec3Q v(Rational(1, 3), Rational(-5, 7), Rational(2));
  const Vec3Q w(Rational(-1, 2), Rational(0), Rational(9, 4));
  for (int a = 0; a < 24; ++a) {
    const Rotation r = Rotation::fromIndex(a);
    EXPECT_EQ(r.apply(v + w), r.apply(v) + r.apply(w));
    EXPECT_EQ(r.inverse().apply(r.apply(v)), v);
    EXPECT_EQ(flexhex::core::dot(r.apply(v), r.apply(w)), flexhex::core::dot(v, w));
  }
}

TEST(Octahedral, AboutAxisQuarterTurns) {
  // A quarter turn about +w maps +u to +v (right-hand rule).
  const Rotation q = Rotation::aboutAxis(Direction(Axis::kW, true), 1);
  EXPECT_EQ(q.apply(Direction(Axis::kU, true)), Direction(Axis::kV, true));
  EXPECT_EQ(q.apply(Direction(Axis::kW, true)), Direction(Axis::kW, true));
  for (int d = 0; d < 6; ++d) {
    const Direction axis = Direction::fromIndex(d);
    EXPECT_TRUE(Rotation::aboutAxis(axis, 4).isIdentity());
    EXPECT_TRUE(Rotation::aboutAxis(axis, 0).isIdentity());
    // About −axis is the inverse of about +axis.
    EXPECT_EQ(Rotation::aboutAxis(axis.opposite(), 1), Rotation::aboutAxis(axis, 1).inverse());
    for (int t = 0; t < 4; ++t) EXPECT_EQ(Rotation::aboutAxis(axis, t).quarterTurnsAbout(axis), t);
  }
  // Exactly 1 + 3·3 + 6 + 8 = 24 elements: identity, 9 face turns, 6 edge turns, 8 vertex turns.
  int fixingAxis = 0;
  for (int a = 0; a < 24; ++a)
    for (int ax = 0; ax < 3; ++ax)
      if (Rotation::fromIndex(a).quarterTurnsAbout(
              Direction(flexhex::core::axisFromIndex(ax), true)))
        ++fixingAxis;
  EXPECT_EQ(fixingAxis, 3 * 4);  // each axis is fixed by 4 rotations
}

TEST(Octahedral, MappingTwoDirections) {
  for (int a = 0; a < 24; ++a) {
    const Rotation r = Rotation::fromIndex(a);
    const Direction u(Axis::kU, true), v(Axis::kV, true);
    EXPECT_EQ(Rotation::mapping(u, r.apply(u), v, r.apply(v)), r);
  }
  EXPECT_FALSE(Rotation::mapping(Direction(Axis::kU, true), Direction(Axis::kV, true),
                                 Direction(Axis::kV, true), Direction(Axis::kV, true))
                   .has_value());
}
