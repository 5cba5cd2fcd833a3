// %g-style numbers for messages (format.hpp).
#include "flexhex/core/format.hpp"

#include <cstdio>

namespace flexhex::core {

std::string formatNumber(double v, int significant) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

}  // namespace flexhex::core
