#pragma once
// The block structure of a block-structured result, checked from the fine mesh itself (shared
// by the unit and data tests).

#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "flexhex/pipeline/block_structured.hpp"

namespace flexhex::testsupport {

/// The block structure of a result, checked from the fine mesh itself: block ids are layout
/// hexes and cover all of them; block h holds n_u·n_v·n_w fine hexes (the counts of its
/// sheets) spanning (n_u+1)(n_v+1)(n_w+1) distinct vertices, as a structured grid does; the
/// fine hex count is the sheets' Σ n_u n_v n_w.
inline void expectBlockStructure(const pipeline::BlockStructuredResult& r) {
  const std::size_t blocks = r.layoutBlocks();
  ASSERT_EQ(r.block.size(), r.mesh.mesh.numHexes());
  std::vector<std::size_t> hexesIn(blocks, 0);
  std::vector<std::set<std::uint32_t>> verticesIn(blocks);
  for (hex::HexId h : r.block.ids()) {
    const std::size_t b = r.block[h].index();
    ASSERT_LT(b, blocks);
    ++hexesIn[b];
    for (std::uint32_t v : r.mesh.mesh.hexes[h.index()]) verticesIn[b].insert(v);
  }
  const std::set<hex::HexId> distinct(r.block.begin(), r.block.end());
  EXPECT_EQ(distinct.size(), blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    const auto& s = r.sheets.hexSheet[hex::HexId::fromIndex(b)];
    const long nu = r.counts.n[s[0]], nv = r.counts.n[s[1]], nw = r.counts.n[s[2]];
    EXPECT_EQ(hexesIn[b], static_cast<std::size_t>(nu * nv * nw)) << "block " << b;
    EXPECT_EQ(verticesIn[b].size(), static_cast<std::size_t>((nu + 1) * (nv + 1) * (nw + 1)))
        << "block " << b;
  }
  EXPECT_EQ(static_cast<long long>(r.mesh.mesh.numHexes()), r.counts.hexes);
}

}  // namespace flexhex::testsupport
