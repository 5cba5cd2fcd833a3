#pragma once
// `flexhex bench --shard I/N` and `--merge`: a bench grid (rows = input × mode × objective ×
// target, in that nesting order) split over processes or machines and put back together.
//
// Slicing is by row index modulo N: shard I (0-based, 0 ≤ I < N) runs the rows r with
// r mod N = I. Modulo rather than contiguous blocks because the grid is ordered by input, and
// inputs listed by size would otherwise give one shard all the large ones. The ids are 0-based
// as Slurm gives them for `--array=0-(N-1)` (`--shard
// $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT`);
// `--shard slurm` reads the array variables itself and also handles other ranges and steps.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace flexhex::cli {

/// One slice of a bench grid: rows r with r % count == index.
struct BenchShard {
  std::size_t index = 0;  ///< 0-based
  std::size_t count = 1;
  [[nodiscard]] bool contains(std::size_t row) const { return row % count == index; }
};

/// Parses "I/N" (0 ≤ I < N, N ≤ 10⁶) or "slurm" (from SLURM_ARRAY_TASK_ID, _MIN, _STEP and
/// _COUNT). Throws core::Error(kInvalidArgument) with what was wrong and how to fix it.
BenchShard parseBenchShard(const std::string& text);

/// The shard of a Slurm job array task from its environment variables (`getenv` passed in for
/// tests): index = (ID − MIN) / STEP, count = COUNT; MIN defaults to 0 and STEP to 1.
BenchShard slurmBenchShard(const std::function<const char*(const char*)>& getenv);

/// Merges bench CSVs written with `--shard` (or whole) into one CSV in the order of the whole
/// grid (by the `row` column) and writes it to `output` atomically. Refuses (core::Error
/// kInvalidInput, naming the files and rows): a header that differs from the first file's, a
/// file without the `row` and `grid_rows` columns, rows of different grids (grid_rows
/// differ), a row given twice, and rows of the grid that no file has (a missing shard).
/// Returns the number of rows written.
std::size_t mergeBenchCsvs(const std::vector<std::filesystem::path>& inputs,
                           const std::filesystem::path& output);

}  // namespace flexhex::cli
