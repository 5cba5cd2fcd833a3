#include "flexhex/core/octahedral.hpp"

namespace flexhex::core {
namespace {

constexpr int determinant(const IntMatrix3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

constexpr IntMatrix3 multiply(const IntMatrix3& a, const IntMatrix3& b) {
  IntMatrix3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

struct Tables {
  std::array<IntMatrix3, Rotation::kCount> matrices{};
  std::array<std::array<std::uint8_t, Rotation::kCount>, Rotation::kCount> then{};
  std::array<std::uint8_t, Rotation::kCount> inverse{};
  std::array<std::array<std::uint8_t, Direction::kCount>, Rotation::kCount> direction{};
};

constexpr int findMatrix(const std::array<IntMatrix3, Rotation::kCount>& ms, const IntMatrix3& m) {
  for (int i = 0; i < Rotation::kCount; ++i)
    if (ms[i] == m) return i;
  return -1;
}

constexpr Tables buildTables() {
  Tables t;
  // Enumerate the 48 signed permutations; keep det = +1. Identity first.
  constexpr std::array<std::array<int, 3>, 6> perms{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  int n = 0;
  for (const auto& p : perms) {
    for (int signs = 0; signs < 8; ++signs) {
      IntMatrix3 m{};
      for (int i = 0; i < 3; ++i) m[i][p[i]] = (signs >> i) & 1 ? -1 : 1;
      if (determinant(m) == 1) t.matrices[n++] = m;
    }
  }
  for (int a = 0; a < Rotation::kCount; ++a) {
    for (int b = 0; b < Rotation::kCount; ++b) {
      // a.then(b) = B·A
      t.then[a][b] =
          static_cast<std::uint8_t>(findMatrix(t.matrices, multiply(t.matrices[b], t.matrices[a])));
    }
  }
  for (int a = 0; a < Rotation::kCount; ++a)
    for (int b = 0; b < Rotation::kCount; ++b)
      if (t.then[a][b] == 0) t.inverse[a] = static_cast<std::uint8_t>(b);
  for (int a = 0; a < Rotation::kCount; ++a) {
    for (int d = 0; d < Direction::kCount; ++d) {
      const int axis = d / 2;
      const int sign = d % 2 == 0 ? 1 : -1;
      for (int i = 0; i < 3; ++i) {
        const int e = t.matrices[a][i][axis] * sign;
        if (e != 0) t.direction[a][d] = static_cast<std::uint8_t>(2 * i + (e > 0 ? 0 : 1));
      }
    }
  }
  return t;
}

constexpr Tables kTables = buildTables();

static_assert(kTables.matrices[0] == IntMatrix3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
              "index 0 must be the identity");

}  // namespace

char axisName(Axis a) {
  return "uvw"[axisIndex(a)];
}

std::ostream& operator<<(std::ostream& os, Direction d) {
  return os << (d.isPositive() ? '+' : '-') << axisName(d.axis());
}

std::optional<Rotation> Rotation::fromMatrix(const IntMatrix3& m) {
  const int i = findMatrix(kTables.matrices, m);
  if (i < 0) return std::nullopt;
  return fromIndex(i);
}

Rotation Rotation::aboutAxis(Direction axis, int quarterTurns) {
  // Quarter turn about +e_k: e_i → e_j, e_j → −e_i for (i, j, k) cyclic.
  const int k = axisIndex(axis.axis());
  const int i = (k + 1) % 3;
  const int j = (k + 2) % 3;
  IntMatrix3 q{};
  q[k][k] = 1;
  q[j][i] = 1;
  q[i][j] = -1;
  int turns = ((quarterTurns % 4) + 4) % 4;
  if (!axis.isPositive()) turns = (4 - turns) % 4;
  Rotation quarter = *fromMatrix(q);
  Rotation r;
  for (int t = 0; t < turns; ++t) r = r.then(quarter);
  return r;
}

std::optional<Rotation> Rotation::mapping(Direction a1, Direction b1, Direction a2, Direction b2) {
  for (int i = 0; i < kCount; ++i) {
    const Rotation r = fromIndex(i);
    if (r.apply(a1) == b1 && r.apply(a2) == b2) return r;
  }
  return std::nullopt;
}

const IntMatrix3& Rotation::matrix() const {
  return kTables.matrices[index_];
}

Rotation Rotation::then(Rotation next) const {
  return fromIndex(kTables.then[index_][next.index_]);
}

Rotation Rotation::inverse() const {
  return fromIndex(kTables.inverse[index_]);
}

Direction Rotation::apply(Direction d) const {
  return Direction::fromIndex(kTables.direction[index_][d.index()]);
}

std::optional<int> Rotation::quarterTurnsAbout(Direction axis) const {
  if (apply(axis) != axis) return std::nullopt;
  for (int t = 0; t < 4; ++t)
    if (aboutAxis(axis, t) == *this) return t;
  return std::nullopt;
}

std::ostream& operator<<(std::ostream& os, Rotation r) {
  os << "Rot" << r.index() << '[';
  const IntMatrix3& m = r.matrix();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (m[i][j] != 0) os << (m[i][j] > 0 ? '+' : '-') << axisName(axisFromIndex(j));
    }
    if (i < 2) os << ' ';
  }
  return os << ']';
}

}  // namespace flexhex::core
