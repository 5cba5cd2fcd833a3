// Limits on quantization targets (quantize_limits.hpp) and the 64-bit hex count: absurd targets
// are refused before any work with the memory they would need; sane ones pass.
#include <gmpxx.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <new>
#include <string>

#include "built_tmesh.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/core/memory.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/quant/quantize_limits.hpp"

namespace {

using flexhex::core::Error;
using flexhex::core::ErrorCode;
namespace quant = flexhex::quant;

/// The message of the kInvalidArgument error `f` throws, or "" (and a test failure).
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument) << e.what();
    return e.message();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(QuantLimits, RefusesNonFiniteOverflowingAndNonPositiveTargets) {
  const double maxHexes = 5e7;
  for (double bad : {std::numeric_limits<double>::infinity(), std::nan(""), 0.0, -5.0}) {
    const std::string m = refusal([&] { quant::checkTarget(bad, maxHexes, 300, 0); });
    EXPECT_TRUE(contains(m, "finite positive")) << m;
  }
  // Beyond the limit: the message says how much memory it would need, compactly.
  for (double huge : {1e20, 1e300, 1e9}) {
    const std::string m = refusal([&] { quant::checkTarget(huge, maxHexes, 300, 0); });
    EXPECT_TRUE(contains(m, "exceeds the limit of 5e+07")) << m;
    EXPECT_TRUE(contains(m, "memory")) << m;
    EXPECT_LT(m.size(), 300u) << m;  // no 300-digit numbers
  }
  const std::string m = refusal([&] { quant::checkTarget(1e9, maxHexes, 300, 0); });
  EXPECT_TRUE(contains(m, "279 GiB")) << m;  // 1e9 · 300 B
}

TEST(QuantLimits, AcceptsTargetsWithinTheLimitAndTheMemory) {
  EXPECT_NO_THROW(quant::checkTarget(1, 5e7, 300, 0));
  EXPECT_NO_THROW(quant::checkTarget(5e7, 5e7, 300, 0));
  EXPECT_NO_THROW(quant::checkTarget(1e6, 5e7, 300, std::size_t{1} << 30));
  // A raised limit lets larger targets through.
  EXPECT_NO_THROW(quant::checkTarget(1e9, 1e10, 300, 0));
}

TEST(QuantLimits, RefusesTargetsThatDoNotFitIntoMemory) {
  // 1e7 hexes at 300 B need ~2.8 GiB: refused with 1 GiB available, accepted with 4 GiB.
  const std::string m =
      refusal([&] { quant::checkTarget(1e7, 5e7, 300, std::size_t{1} << 30, "hex meshing"); });
  EXPECT_TRUE(contains(m, "does not fit into memory")) << m;
  EXPECT_TRUE(contains(m, "hex meshing")) << m;
  EXPECT_TRUE(contains(m, "1 GiB")) << m;
  EXPECT_NO_THROW(quant::checkTarget(1e7, 5e7, 300, std::size_t{4} << 30));
}

TEST(QuantLimits, RefusesBadLimitsAndOtherOptions) {
  for (double badLimit : {0.0, std::nan(""), std::numeric_limits<double>::infinity(), 1e13})
    EXPECT_TRUE(contains(refusal([&] { quant::checkTarget(10, badLimit, 300, 0); }), "limit"));

  quant::QuantizeOptions o;
  EXPECT_NO_THROW(quant::checkQuantizeOptions(o));
  o.timeLimitSeconds = std::nan("");
  EXPECT_TRUE(contains(refusal([&] { quant::checkQuantizeOptions(o); }), "time limit"));
  o = {};
  o.timeLimitSeconds = -1;
  EXPECT_TRUE(contains(refusal([&] { quant::checkQuantizeOptions(o); }), "time limit"));
  o = {};
  o.indexLow = 2;
  o.indexHigh = -1;
  EXPECT_TRUE(contains(refusal([&] { quant::checkQuantizeOptions(o); }), "index bound"));
  o = {};
  o.targetHexes = 1e20;
  EXPECT_TRUE(contains(refusal([&] { quant::checkQuantizeOptions(o); }), "exceeds the limit"));
  // Out of the CLI's ranges (the library and Python took them silently: −5 meant "off").
  o = {};
  o.relaxTrials = -1;
  EXPECT_TRUE(contains(refusal([&] { quant::checkQuantizeOptions(o); }), "relax trials"));
  o = {};
  o.clusterBranches = -5;
  EXPECT_TRUE(contains(refusal([&] { quant::checkQuantizeOptions(o); }), "cluster branches"));
  o.clusterBranches = quant::kMaxRetrials + 1;
  EXPECT_TRUE(contains(refusal([&] { quant::checkQuantizeOptions(o); }), "cluster branches"));
  o.clusterBranches = -1;
  EXPECT_NO_THROW(quant::checkQuantizeOptions(o));
}

TEST(QuantLimits, QuantizeRefusesAbsurdTargetsBeforeWork) {
  flexhex::generate::BoxOptions b;
  b.nx = b.ny = b.nz = 1;
  b.withWalls = true;
  const flexhex::testing::Built built = flexhex::testing::build(flexhex::generate::box(b));
  for (double target : {1e20, 1e40, 1e300, std::numeric_limits<double>::infinity(), std::nan("")}) {
    quant::QuantizeOptions o;
    o.targetHexes = target;
    (void)refusal([&] { (void)quant::quantize(built.map, built.tm, o); });
  }
  // The same call with a sane target works.
  quant::QuantizeOptions o;
  o.targetHexes = 8;
  EXPECT_EQ(quant::quantize(built.map, built.tm, o).hexes, 8);
}

TEST(QuantLimits, HexCountOverflowIsAnErrorNotAWrapAround) {
  flexhex::generate::BoxOptions b;
  b.nx = b.ny = b.nz = 1;
  b.withWalls = true;
  const flexhex::testing::Built built = flexhex::testing::build(flexhex::generate::box(b));
  quant::Quantization q(built.tm.arcs.size(), 1000);
  EXPECT_EQ(quant::hexCount(built.tm, q), 1000000000);
  // 2^22 per side: 2^66 hexes, which used to wrap around to a small number.
  std::fill(q.begin(), q.end(), 1L << 22);
  (void)refusal([&] { (void)quant::hexCount(built.tm, q); });
}

TEST(CoreMemory, AvailableMemoryAndByteFormatting) {
  EXPECT_GT(flexhex::core::availableMemoryBytes(), std::size_t{1} << 20);
  EXPECT_EQ(flexhex::core::formatBytes(800), "800 B");
  EXPECT_EQ(flexhex::core::formatBytes(1536), "1.5 KiB");
  EXPECT_EQ(flexhex::core::formatBytes(3.0 * (1 << 30)), "3 GiB");
}

// Address-space limits cannot be used under AddressSanitizer (it reserves terabytes).
#if !defined(__SANITIZE_ADDRESS__)
/// In a child process limited to its current address space + 512 MiB: an 8 GiB GMP number
/// fails. Returns the child's exit status: 0 = bad_alloc caught, otherwise killed or aborted.
int gmpOutOfMemoryInChild(bool throwing) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::size_t vmKb = 0;
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
      if (line.rfind("VmSize:", 0) == 0) vmKb = std::stoul(line.substr(7));
    const rlimit limit{vmKb * 1024 + (std::size_t{512} << 20),
                       vmKb * 1024 + (std::size_t{512} << 20)};
    if (::setrlimit(RLIMIT_AS, &limit) != 0) _exit(5);
    if (throwing) flexhex::core::useThrowingGmpAllocator();
    try {
      mpz_class a = 1;
      a <<= (1UL << 36);
    } catch (const std::bad_alloc&) {
      _exit(0);
    }
    _exit(3);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(CoreMemory, GmpOutOfMemoryThrowsBadAllocInsteadOfAborting) {
  EXPECT_EQ(gmpOutOfMemoryInChild(true), 0);
  // GMP's default allocator aborts: the reason the CLI installs the throwing one.
  const int status = gmpOutOfMemoryInChild(false);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT) << status;
}
#endif

}  // namespace
