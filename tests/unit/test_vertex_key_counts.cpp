// The verifier's bucketed key counts against a plain sort of the same keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "flexhex/hex/detail/vertex_key_counts.hpp"

namespace flexhex::hex {
namespace {

using Key3 = std::array<HexVertexId, 3>;

TEST(VertexKeyCounts, MatchesSortedCountsInOrder) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::uint32_t> vertex(0, 40);
  std::vector<Key3> keys;
  for (int i = 0; i < 3000; ++i) {
    std::array<std::uint32_t, 3> v{vertex(rng), vertex(rng), vertex(rng)};
    std::sort(v.begin(), v.end());
    keys.push_back({HexVertexId(v[0]), HexVertexId(v[1]), HexVertexId(v[2])});
  }
  std::map<Key3, std::size_t> expected;
  for (const Key3& k : keys) ++expected[k];
  const detail::VertexKeyCounts<3> counts(41, [&](auto sink) {
    for (const Key3& k : keys) sink(k);
  });
  EXPECT_EQ(counts.size(), expected.size());
  std::vector<std::pair<Key3, std::size_t>> seen;
  counts.forEach([&](const Key3& k, std::size_t n) { seen.emplace_back(k, n); });
  const std::vector<std::pair<Key3, std::size_t>> sorted(expected.begin(), expected.end());
  EXPECT_EQ(seen, sorted);
  for (const auto& [k, n] : expected) EXPECT_EQ(counts.count(k), n);
  EXPECT_EQ(counts.count({HexVertexId(3), HexVertexId(2), HexVertexId(1)}), 0u);  // not sorted
  EXPECT_EQ(counts.count({HexVertexId(41), HexVertexId(41), HexVertexId(41)}), 0u);
}

TEST(VertexKeyCounts, EmptyAndVertexWithoutKeys) {
  const detail::VertexKeyCounts<2> none(5, [](auto) {});
  EXPECT_EQ(none.size(), 0u);
  EXPECT_EQ(none.count({HexVertexId(0), HexVertexId(1)}), 0u);
  const detail::VertexKeyCounts<2> one(5, [](auto sink) {
    sink(std::array<HexVertexId, 2>{HexVertexId(4), HexVertexId(4)});
    sink(std::array<HexVertexId, 2>{HexVertexId(4), HexVertexId(4)});
  });
  EXPECT_EQ(one.size(), 1u);
  EXPECT_EQ(one.count({HexVertexId(4), HexVertexId(4)}), 2u);
  EXPECT_EQ(one.count({HexVertexId(0), HexVertexId(4)}), 0u);
}

}  // namespace
}  // namespace flexhex::hex
