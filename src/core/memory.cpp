#include "flexhex/core/memory.hpp"

#include <gmp.h>
#include <sys/resource.h>
#include <unistd.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <new>
#include <string>

namespace flexhex::core {
namespace {

/// Lowers `limit` to `value` if value is known (non-zero) and smaller.
void lowerTo(std::size_t& limit, std::size_t value) {
  if (value != 0 && (limit == 0 || value < limit)) limit = value;
}

std::size_t rlimitBytes(int resource) {
  rlimit r{};
  if (::getrlimit(resource, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return 0;
  return static_cast<std::size_t>(r.rlim_cur);
}

/// cgroup v2 limit of this process's group ("max" means none).
std::size_t cgroupBytes() {
  std::ifstream in("/sys/fs/cgroup/memory.max");
  std::string value;
  if (!(in >> value) || value == "max") return 0;
  try {
    return static_cast<std::size_t>(std::stoull(value));
  } catch (const std::exception&) {
    return 0;
  }
}

/// Free lists for GMP's one- and two-limb blocks. Nearly every number of a seamless map
/// (47–50-bit numerators over 2^42–2^46) has one-limb numerator and denominator; malloc gives
/// each 8-byte limb a 32-byte chunk and costs ~20–40 ns a call, a free list 8 bytes and a few ns.
/// Slots are carved from 64 KiB chunks and never returned to malloc (the lists stay as large
/// as the peak). GMP passes the block size to free and realloc, so no header is needed. A
/// block that malloc gave GMP before this allocator was installed and is freed through it just
/// joins the list of its size (its capacity is at least that size), which is harmless.
/// Not thread-safe: the library is single-threaded (a thread_local pool would make it so).
class SmallBlockPool {
 public:
  static constexpr std::size_t kSlot = 8;
  static constexpr std::size_t kClasses = 2;  ///< 8 and 16 bytes

  static bool handles(std::size_t n) { return n != 0 && n <= kSlot * kClasses; }
  void* allocate(std::size_t n) {
    const std::size_t c = (n - 1) / kSlot;
    Node*& head = free_[c];
    if (head == nullptr) refill(c);
    Node* p = head;
    head = p->next;
    return p;
  }
  void release(void* p, std::size_t n) {
    Node*& head = free_[(n - 1) / kSlot];
    Node* node = static_cast<Node*>(p);
    node->next = head;
    head = node;
  }

 private:
  struct Node {
    Node* next;
  };
  static constexpr std::size_t kChunk = std::size_t{64} << 10;
  void refill(std::size_t c) {
    const std::size_t size = kSlot * (c + 1);
    auto* chunk = static_cast<char*>(std::malloc(kChunk));
    if (chunk == nullptr) throw std::bad_alloc();
    for (std::size_t off = 0; off + size <= kChunk; off += size) release(chunk + off, size);
  }
  std::array<Node*, kClasses> free_{};
};

SmallBlockPool& pool() {
  static SmallBlockPool p;  // trivially destructible: still usable while statics are destroyed
  return p;
}

void* gmpAllocate(std::size_t n) {
  if (SmallBlockPool::handles(n)) return pool().allocate(n);
  void* p = std::malloc(n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

void* gmpReallocate(void* old, std::size_t oldSize, std::size_t n) {
  const bool oldPooled = SmallBlockPool::handles(oldSize);
  if (oldPooled || SmallBlockPool::handles(n)) {
    if (oldPooled && SmallBlockPool::handles(n) && (oldSize - 1) / 8 == (n - 1) / 8) return old;
    void* p = gmpAllocate(n);
    std::memcpy(p, old, std::min(oldSize, n));
    if (oldPooled)
      pool().release(old, oldSize);
    else
      std::free(old);
    return p;
  }
  void* p = std::realloc(old, n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

void gmpFree(void* p, std::size_t size) {
  if (SmallBlockPool::handles(size))
    pool().release(p, size);
  else
    std::free(p);
}

}  // namespace

void useThrowingGmpAllocator() {
  mp_set_memory_functions(gmpAllocate, gmpReallocate, gmpFree);
}

std::size_t availableMemoryBytes() {
  std::size_t limit = 0;
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && pageSize > 0)
    lowerTo(limit, static_cast<std::size_t>(pages) * static_cast<std::size_t>(pageSize));
  lowerTo(limit, rlimitBytes(RLIMIT_AS));
  lowerTo(limit, rlimitBytes(RLIMIT_DATA));
  lowerTo(limit, cgroupBytes());
  return limit;
}

void keepFreedMemory() {
#if defined(__GLIBC__)
  // Blocks up to kHeapBlockBytes from the heap rather than one mmap each, and the heap's free
  // top kept rather than trimmed. Larger blocks stay mmapped and go back to the system when
  // freed: at 10⁶ hexes (2012_fandisk) the same CPU time as with every block on the heap
  // (M_MMAP_MAX = 0), at 251 instead of 264 MiB peak.
  constexpr int kHeapBlockBytes = 64 << 20;
  mallopt(M_MMAP_THRESHOLD, kHeapBlockBytes);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
#endif
}

std::string formatBytes(double bytes) {
  static constexpr std::array<const char*, 7> kUnits{"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  std::size_t unit = 0;
  while (bytes >= 1024 && unit + 1 < kUnits.size()) {
    bytes /= 1024;
    ++unit;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g %s", bytes, kUnits[unit]);
  return buf;
}

}  // namespace flexhex::core
