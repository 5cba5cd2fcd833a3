#pragma once
/// Disjoint sets over dense indices 0 … n−1 (path halving; the smaller index is the root, so
/// roots are deterministic). Used to merge grid points (hex_connectivity), coarse edges into
/// sheets (sheets) and irregular hex edges into singular curves (verify).

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace flexhex::hex::detail {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n = 0) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
  }
  /// A new singleton set; returns its index.
  std::uint32_t add() {
    parent_.push_back(static_cast<std::uint32_t>(parent_.size()));
    return parent_.back();
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  [[nodiscard]] std::size_t size() const { return parent_.size(); }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace flexhex::hex::detail
