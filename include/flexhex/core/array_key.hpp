#pragma once
/// Comparisons of small sorted-vertex keys (std::array of 32-bit indices) for the face and edge
/// sorts of the reader and the tet mesh: std::array's == calls memcmp, which was ~8% of reading
/// a large mesh (issue #12); element-wise loops over a fixed N compile to a few compares.

#include <array>
#include <cstddef>
#include <cstdint>

namespace flexhex::core {

template <std::size_t N>
constexpr bool keyEqual(const std::array<std::uint32_t, N>& a,
                        const std::array<std::uint32_t, N>& b) {
  for (std::size_t i = 0; i < N; ++i)
    if (a[i] != b[i]) return false;
  return true;
}

/// Lexicographic order (the order std::array's < gives).
template <std::size_t N>
constexpr bool keyLess(const std::array<std::uint32_t, N>& a,
                       const std::array<std::uint32_t, N>& b) {
  for (std::size_t i = 0; i < N; ++i)
    if (a[i] != b[i]) return a[i] < b[i];
  return false;
}

}  // namespace flexhex::core
