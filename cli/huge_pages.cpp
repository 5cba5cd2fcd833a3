// The CLI's global operator new: as the default (malloc, the new-handler loop, bad_alloc), and
// large blocks are advised to use transparent huge pages (heap_pages.cpp does the same for the
// first 64 MiB of heap, where the small blocks go).
//
// Why: at 10⁶ hexes (2012_fandisk) page faults on fresh memory were ~18% of the job's samples
// (verification, connectivity and placement fill new vectors of 10–100 MB). This machine's
// kernel gives huge pages only to advised ranges (transparent_hugepage = madvise), and glibc
// advises only with the GLIBC_TUNABLES setting glibc.malloc.hugetlb=1, which a program cannot set
// for itself. One madvise per block of ≥ 4 MiB (a few hundred calls at 10⁶ hexes) cuts the faults
// 512-fold on those blocks.
#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

// Under AddressSanitizer its own operator new stays (it checks new/delete pairing).
#if defined(__SANITIZE_ADDRESS__)
#define FLEXHEX_OWN_OPERATOR_NEW 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FLEXHEX_OWN_OPERATOR_NEW 0
#endif
#endif
#ifndef FLEXHEX_OWN_OPERATOR_NEW
#define FLEXHEX_OWN_OPERATOR_NEW 1
#endif

#if FLEXHEX_OWN_OPERATOR_NEW

namespace {

/// Asks for huge pages on the 2 MiB-aligned interior of [p, p + n) if n is at least 4 MiB; a
/// refusal (no THP support, a kernel that ignores it) leaves ordinary pages, so the result is
/// not checked.
void adviseHugePages([[maybe_unused]] void* p, [[maybe_unused]] std::size_t n) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  if (n < 2 * kHuge) return;
  const auto start = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t begin = (start + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (start + n) & ~(kHuge - 1);
  if (end > begin) (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

}  // namespace

void* operator new(std::size_t n) {
  for (;;) {
    if (void* p = std::malloc(n == 0 ? 1 : n)) {
      adviseHugePages(p, n);
      return p;
    }
    const std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

void* operator new[](std::size_t n) {
  return ::operator new(n);
}

void operator delete(void* p) noexcept {
  std::free(p);
}

void operator delete[](void* p) noexcept {
  std::free(p);
}

void operator delete(void* p, std::size_t /*n*/) noexcept {
  std::free(p);
}

void operator delete[](void* p, std::size_t /*n*/) noexcept {
  std::free(p);
}

#endif  // FLEXHEX_OWN_OPERATOR_NEW
