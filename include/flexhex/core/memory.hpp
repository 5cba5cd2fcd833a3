#pragma once
/// How much memory this process may use, for refusing work that cannot fit before it starts.

#include <cstddef>
#include <string>

namespace flexhex::core {

/// The smallest of: physical memory, the address-space and data-segment limits (ulimit -v,
/// ulimit -d) and the cgroup v2 memory limit (containers, Slurm). 0 if none is known.
std::size_t availableMemoryBytes();

/// Makes GMP report a failed allocation by throwing std::bad_alloc instead of printing
/// "GNU MP: Cannot allocate memory" and aborting (its default), so that running out of memory
/// in exact arithmetic is reported like any other. Process-wide; call once at startup (the CLI
/// does). GMP objects being built when it throws may leak: meant for ending the job cleanly.
/// Blocks of one or two limbs (nearly all numbers of a seamless map) come from free lists
/// instead of malloc: 8 instead of 32 bytes per limb and a few ns per call (not thread-safe;
/// the library is single-threaded).
void useThrowingGmpAllocator();

/// Keeps memory that the process frees for its own reuse (glibc: blocks up to 64 MiB from the
/// heap rather than one mmap each, no trimming) instead of handing it back to the system and
/// faulting fresh zeroed pages in for the next large vector. The hexmesh job allocates and frees
/// many vectors of 10⁶ entries; at 10⁶ hexes this took 0.6 s of system time of 6.5 s CPU. Peak RSS
/// grows a little (reuse is not perfect). Process-wide; call once at startup (the CLI does); no
/// effect without glibc.
void keepFreedMemory();

/// "1.5 GiB", "340 MiB", "12 KiB", "800 B": a byte count for messages (binary units, 3 digits).
std::string formatBytes(double bytes);

}  // namespace flexhex::core
