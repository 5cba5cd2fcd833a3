// adviseHeapHugePages(): the first 64 MiB of heap on transparent huge pages.
//
// Why: a `quantize --target 10000` run on a 5 600-tet sample touches ~24 MiB of heap, and on this
// VM a page fault costs ~9 µs (20 MiB of fresh 4 KiB pages: 47 ms; advised, on 2 MiB pages:
// 5–9 ms), so its ~2 800 heap faults were ~12% of its CPU time (s06c_dodecahedron: 3 140 → 1 160
// faults, 176 → 154 ms). glibc grows the heap in small brk steps that the kernel backs with 4 KiB
// pages unless the range is advised (transparent_hugepage = madvise here), and huge_pages.cpp's
// operator new only advises single blocks of ≥ 4 MiB. So the heap is grown once by kHeapPad
// (address space only: pages are still allocated when first touched, 2 MiB at a time) and that
// range is advised; growth beyond it stays as before. Cost: a small run's peak RSS rounds up to
// whole 2 MiB pages (a few MiB more).
#include <cstdint>
#include <cstdlib>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

#include "cli_common.hpp"

namespace flexhex::cli {

void adviseHeapHugePages() {
#if defined(__linux__) && defined(__GLIBC__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t kHeapPad = std::size_t{64} << 20;
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  constexpr int kDefaultTopPad = 128 << 10;  // glibc's DEFAULT_TOP_PAD
  mallopt(M_TOP_PAD, static_cast<int>(kHeapPad));
  const auto before = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  // A block above the heap's free top and below the mmap threshold (core::keepFreedMemory, called
  // first), so that malloc extends the heap by the pad; volatile so that the pair is not elided.
  void* volatile probe = std::malloc(kHuge);
  const auto after = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  std::free(probe);
  mallopt(M_TOP_PAD, kDefaultTopPad);
  const std::uintptr_t begin = (before + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = after & ~(kHuge - 1);
  // A refusal (no THP, an old kernel) leaves ordinary pages: not checked.
  if (end > begin) (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

}  // namespace flexhex::cli
