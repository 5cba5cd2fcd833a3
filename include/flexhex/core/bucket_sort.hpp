#pragma once
/// Sorting mesh incidence records (half-faces, edges, tets keyed by vertex ids) by a counting
/// sort on their first key followed by std::sort inside each bucket (issue #12: the reader's
/// and TetMesh's sorts of 4–6 records per tet were ~9% of `tmesh --validate`). The records are
/// written straight into their buckets by a second pass of the generator, so no second array of
/// records is needed; the result is the order of `less`, exactly as one std::sort would give it.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace flexhex::core {

/// `generate(emit)` must call emit(record) for the same records, in the same order, each time it
/// is called (it is called twice). `bucketOf(record)` < buckets must be the most significant
/// part of `less`: bucketOf(a) < bucketOf(b) implies less(a, b).
template <class T, class Generate, class BucketOf, class Less>
std::vector<T> bucketSorted(std::size_t buckets, Generate&& generate, BucketOf&& bucketOf,
                            Less&& less) {
  std::vector<std::size_t> start(buckets + 1, 0);
  generate([&](const T& r) { ++start[bucketOf(r) + 1]; });
  for (std::size_t b = 0; b < buckets; ++b) start[b + 1] += start[b];
  std::vector<T> out(start[buckets]);
  {
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    generate([&](const T& r) { out[next[bucketOf(r)]++] = r; });
  }
  for (std::size_t b = 0; b < buckets; ++b) {
    const auto first = out.begin() + static_cast<std::ptrdiff_t>(start[b]);
    const auto last = out.begin() + static_cast<std::ptrdiff_t>(start[b + 1]);
    if (last - first > 1) std::sort(first, last, less);
  }
  return out;
}

}  // namespace flexhex::core
