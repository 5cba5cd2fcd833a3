#pragma once
/// Numbers in messages: %g-style, so that 1e-30 does not print as std::to_string's 0.000000
/// and DBL_MAX not with 300 digits.

#include <string>

namespace flexhex::core {

/// `v` in %.*g with `significant` digits (6 by default), e.g. "1e-30", "0.001", "1.79769e+308".
std::string formatNumber(double v, int significant = 6);

}  // namespace flexhex::core
