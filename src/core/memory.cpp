#include "flexhex/core/memory.hpp"

#include <gmp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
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

void* gmpAllocate(std::size_t n) {
  void* p = std::malloc(n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

void* gmpReallocate(void* old, std::size_t /*oldSize*/, std::size_t n) {
  void* p = std::realloc(old, n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

void gmpFree(void* p, std::size_t /*size*/) {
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
