// Point location among tets: the hit holds the point and its weights reproduce it, on a cube
// of 6 × n³ tets, for random points and for grid points on shared faces, edges and vertices.
#include <gtest/gtest.h>

#include <random>

#include "flexhex/hex/detail/simplex_locator.hpp"

namespace flexhex::hex {
namespace {

using Locator = SimplexLocator<3>;

/// The unit cube split into n³ cells of 6 tets each (Kuhn triangulation).
std::vector<Locator::Simplex> kuhnCube(int n) {
  const std::array<std::array<int, 3>, 6> orders{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  std::vector<Locator::Simplex> tets;
  const double h = 1.0 / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (const auto& order : orders) {
          Locator::Simplex s{};
          std::array<int, 3> c{i, j, k};
          for (int a = 0; a < 3; ++a) s[0][static_cast<std::size_t>(a)] = c[a] * h;
          for (std::size_t step = 0; step < 3; ++step) {
            ++c[order[step]];
            for (int a = 0; a < 3; ++a) s[step + 1][static_cast<std::size_t>(a)] = c[a] * h;
          }
          tets.push_back(s);
        }
  return tets;
}

void expectHolds(const Locator& locator, const std::vector<Locator::Simplex>& tets,
                 const Locator::Point& p) {
  const Locator::Hit hit = locator.locate(p);
  ASSERT_GE(hit.simplex, 0);
  EXPECT_LE(hit.outside, 1e-12);
  const Locator::Simplex& s = tets[static_cast<std::size_t>(hit.simplex)];
  for (std::size_t a = 0; a < 3; ++a) {
    double x = 0;
    for (std::size_t i = 0; i < 4; ++i) x += hit.weights[i] * s[i][a];
    EXPECT_NEAR(x, p[a], 1e-12);
  }
}

TEST(SimplexLocator, FindsTheTetOfInteriorAndBoundaryPoints) {
  const std::vector<Locator::Simplex> tets = kuhnCube(5);
  const Locator locator(tets);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int t = 0; t < 2000; ++t) expectHolds(locator, tets, {u(rng), u(rng), u(rng)});
  // Grid points of a finer grid lie on tet faces, edges and vertices.
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j)
      for (int k = 0; k <= 10; ++k) expectHolds(locator, tets, {i / 10.0, j / 10.0, k / 10.0});
}

TEST(SimplexLocator, PointOffTheDomainGetsTheNearestTet) {
  const std::vector<Locator::Simplex> tets = kuhnCube(3);
  const Locator locator(tets);
  const Locator::Hit hit = locator.locate({1.5, 0.5, 0.5});
  ASSERT_GE(hit.simplex, 0);
  EXPECT_GT(hit.outside, 0.1);
  // Clamped weights: a point of a tet of the last layer of cells, x in [2/3, 1].
  const Locator::Simplex& s = tets[static_cast<std::size_t>(hit.simplex)];
  double x = 0;
  for (std::size_t i = 0; i < 4; ++i) x += hit.weights[i] * s[i][0];
  EXPECT_GE(x, 2.0 / 3.0 - 1e-12);
  EXPECT_LE(x, 1.0 + 1e-12);
}

}  // namespace
}  // namespace flexhex::hex
