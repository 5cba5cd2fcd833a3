// A quantization is read by ArcId only. Built twice: as is it must compile (the control, so
// that the other build fails for the indexing alone); with FLEXHEX_RAW_INDEX it must NOT
// compile (a raw arc index, as a std::vector<long> allowed).
#include "flexhex/quant/quantization.hpp"

int main() {
  const flexhex::quant::Quantization q = flexhex::quant::toQuantization({0, 1, 2});
#ifdef FLEXHEX_RAW_INDEX
  return static_cast<int>(q[1]);
#else
  return static_cast<int>(q[flexhex::core::ArcId(1)]) - 1;
#endif
}
