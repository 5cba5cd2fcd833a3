#pragma once
/// Multiplicities of sorted vertex tuples (hex edges, quads, hexes) without a global sort:
/// a counting sort by the tuple's smallest vertex puts equal tuples into one bucket of a few
/// entries, sorted and merged locally. Iteration visits the distinct tuples in lexicographic
/// order, as sorting all of them would. Used by the independent verification (verify.cpp),
/// where sorting 12 M edge keys at 10⁶ hexes was a third of the whole job.

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "flexhex/hex/hex_connectivity.hpp"

namespace flexhex::hex::detail {

template <std::size_t N>
class VertexKeyCounts {
 public:
  using Key = std::array<HexVertexId, N>;  ///< ascending
  using Rest = std::array<HexVertexId, N - 1>;

  VertexKeyCounts() = default;

  /// emit(sink) must call sink(key) for every occurrence of a key (ascending vertices,
  /// key[0] < numVertices), and the same keys each time: it is called twice.
  template <class Emit>
  VertexKeyCounts(std::size_t numVertices, Emit emit) : offset_(numVertices + 1, 0) {
    emit([&](const Key& k) { ++offset_[k[0].index() + 1]; });
    for (std::size_t v = 0; v < numVertices; ++v) offset_[v + 1] += offset_[v];
    std::vector<Rest> rest(offset_.back());
    std::vector<std::uint32_t> fill(offset_.begin(), offset_.end() - 1);
    emit([&](const Key& k) {
      Rest r;
      std::copy(k.begin() + 1, k.end(), r.begin());
      rest[fill[k[0].index()]++] = r;
    });
    // Sort and merge every bucket in place; offsets then index the distinct keys.
    std::uint32_t out = 0;
    for (std::size_t v = 0; v < numVertices; ++v) {
      const std::uint32_t begin = offset_[v], end = offset_[v + 1];
      offset_[v] = out;
      if (end - begin > 1) std::sort(rest.begin() + begin, rest.begin() + end);
      for (std::uint32_t i = begin; i < end;) {
        std::uint32_t j = i;
        while (j < end && rest[j] == rest[i]) ++j;
        rest[out] = rest[i];
        count_.push_back(j - i);
        ++out;
        i = j;
      }
    }
    offset_[numVertices] = out;
    rest.resize(out);
    rest.shrink_to_fit();
    rest_ = std::move(rest);
  }

  /// Number of distinct keys.
  [[nodiscard]] std::size_t size() const { return rest_.size(); }

  /// How often k occurred (0 if never or if k[0] is out of range).
  [[nodiscard]] std::size_t count(const Key& k) const {
    const std::size_t v = k[0].index();
    if (v + 1 >= offset_.size()) return 0;
    Rest r;
    std::copy(k.begin() + 1, k.end(), r.begin());
    for (std::uint32_t i = offset_[v]; i < offset_[v + 1]; ++i)
      if (rest_[i] == r) return count_[i];
    return 0;
  }

  /// fn(key, count) for every distinct key, in lexicographic order.
  template <class Fn>
  void forEach(Fn fn) const {
    for (std::size_t v = 0; v + 1 < offset_.size(); ++v) {
      Key k;
      k[0] = HexVertexId(static_cast<std::uint32_t>(v));
      for (std::uint32_t i = offset_[v]; i < offset_[v + 1]; ++i) {
        std::copy(rest_[i].begin(), rest_[i].end(), k.begin() + 1);
        fn(static_cast<const Key&>(k), static_cast<std::size_t>(count_[i]));
      }
    }
  }

 private:
  std::vector<std::uint32_t> offset_;  ///< per smallest vertex, into rest_ / count_
  std::vector<Rest> rest_;
  std::vector<std::uint32_t> count_;
};

}  // namespace flexhex::hex::detail
