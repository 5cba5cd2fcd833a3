#pragma once
/// The 12 edges of a hex in VTK corner order (0–3 bottom, 4–7 top), shared by the verifier
/// and the untangler's region smoothing.

#include <array>

namespace flexhex::hex::detail {

inline constexpr std::array<std::array<int, 2>, 12> kHexEdges{{{0, 1},
                                                               {1, 2},
                                                               {2, 3},
                                                               {3, 0},
                                                               {4, 5},
                                                               {5, 6},
                                                               {6, 7},
                                                               {7, 4},
                                                               {0, 4},
                                                               {1, 5},
                                                               {2, 6},
                                                               {3, 7}}};

}  // namespace flexhex::hex::detail
