// Bench grid shards and merging them back (bench_shards.hpp).
#include "bench_shards.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "flexhex/core/error.hpp"
#include "flexhex/io/text_file.hpp"

namespace flexhex::cli {
namespace {

using core::Error;
using core::ErrorCode;
namespace fs = std::filesystem;

constexpr std::size_t kMaxShards = 1000000;

/// A whole non-negative decimal integer, or false (no sign, no spaces, no trailing text).
bool parseCount(const std::string& s, std::size_t& value) {
  if (s.empty() || s.size() > 12) return false;
  std::size_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + static_cast<std::size_t>(c - '0');
  }
  value = v;
  return true;
}

BenchShard checkedShard(std::size_t index, std::size_t count, const std::string& what) {
  if (count == 0 || count > kMaxShards)
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("--shard {}: the shard count must be 1 … {}", what, kMaxShards));
  if (index >= count)
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("--shard {}: shard ids are 0-based (0 … {}); for a Slurm array "
                            "numbered from 1 use --shard slurm",
                            what, count - 1));
  return {index, count};
}

/// The records of a CSV text (RFC 4180 quoting: a quoted field may hold commas, quotes as
/// "" and line breaks), each as its raw text without the line break and its first fields.
struct CsvRecord {
  std::string text;
  std::vector<std::string> fields;
  std::size_t line = 0;  ///< 1-based line where the record starts
};

std::vector<CsvRecord> splitCsv(const std::string& data, std::size_t wantFields) {
  std::vector<CsvRecord> out;
  std::size_t i = 0, line = 1;
  while (i < data.size()) {
    CsvRecord r;
    r.line = line;
    std::string field;
    bool quoted = false, done = false;
    const std::size_t start = i;
    for (; i < data.size() && !done; ++i) {
      const char c = data[i];
      if (quoted) {
        if (c == '"' && i + 1 < data.size() && data[i + 1] == '"') {
          field += '"';
          ++i;
        } else if (c == '"') {
          quoted = false;
        } else {
          if (c == '\n') ++line;
          field += c;
        }
      } else if (c == '"') {
        quoted = true;
      } else if (c == ',' || c == '\n') {
        if (r.fields.size() < wantFields) r.fields.push_back(field);
        field.clear();
        if (c == '\n') {
          ++line;
          done = true;
          r.text = data.substr(start, i - start);
        }
      } else if (c != '\r') {
        field += c;
      }
    }
    if (!done) {  // last record without a line break
      if (r.fields.size() < wantFields) r.fields.push_back(field);
      r.text = data.substr(start);
    }
    while (!r.text.empty() && r.text.back() == '\r') r.text.pop_back();
    if (!r.text.empty()) out.push_back(std::move(r));
  }
  return out;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::kIo, "cannot open bench CSV", {path.string(), 0});
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error(ErrorCode::kIo, "cannot read bench CSV", {path.string(), 0});
  return ss.str();
}

}  // namespace

BenchShard slurmBenchShard(const std::function<const char*(const char*)>& getenv) {
  auto number = [&](const char* name, const char* fallback) {
    const char* v = getenv(name);
    if ((!v || !*v) && fallback) v = fallback;
    std::size_t n = 0;
    if (!v || !*v)
      throw Error(
          ErrorCode::kInvalidArgument,
          fmt::format("--shard slurm: {} is not set (not inside a Slurm job array?)", name));
    if (!parseCount(v, n))
      throw Error(ErrorCode::kInvalidArgument,
                  fmt::format("--shard slurm: {}={} is not a non-negative integer", name, v));
    return n;
  };
  const std::size_t id = number("SLURM_ARRAY_TASK_ID", nullptr);
  const std::size_t count = number("SLURM_ARRAY_TASK_COUNT", nullptr);
  const std::size_t min = number("SLURM_ARRAY_TASK_MIN", "0");
  const std::size_t step = number("SLURM_ARRAY_TASK_STEP", "1");
  if (step == 0 || id < min || (id - min) % step != 0)
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("--shard slurm: task id {} is not MIN {} + k·STEP {}", id, min, step));
  return checkedShard((id - min) / step, count,
                      fmt::format("slurm (task {} of {} from {} step {})", id, count, min, step));
}

BenchShard parseBenchShard(const std::string& text) {
  if (text == "slurm") return slurmBenchShard([](const char* name) { return std::getenv(name); });
  const std::size_t slash = text.find('/');
  std::size_t index = 0, count = 0;
  if (slash == std::string::npos || !parseCount(text.substr(0, slash), index) ||
      !parseCount(text.substr(slash + 1), count))
    throw Error(
        ErrorCode::kInvalidArgument,
        fmt::format("--shard {}: expected I/N (0-based shard I of N, e.g. 0/4) or slurm", text));
  return checkedShard(index, count, text);
}

std::size_t mergeBenchCsvs(const std::vector<fs::path>& inputs, const fs::path& output) {
  if (inputs.empty()) throw Error(ErrorCode::kInvalidArgument, "--merge: no CSV files given");
  std::string header;
  std::size_t gridRows = 0;
  fs::path gridRowsFrom;
  struct Placed {
    std::string text;
    fs::path file;
    std::size_t line;
  };
  std::map<std::size_t, Placed> rows;
  for (const fs::path& input : inputs) {
    const std::vector<CsvRecord> records = splitCsv(slurp(input), 2);
    if (records.empty())
      throw Error(ErrorCode::kInvalidInput, "empty file: not a bench CSV", {input.string(), 0});
    const CsvRecord& head = records.front();
    if (head.fields.size() < 2 || head.fields[0] != "row" || head.fields[1] != "grid_rows")
      throw Error(ErrorCode::kInvalidInput,
                  "the header does not start with row,grid_rows: not written by this "
                  "version of `flexhex bench`",
                  {input.string(), 1});
    if (header.empty()) {
      header = head.text;
    } else if (head.text != header) {
      throw Error(ErrorCode::kInvalidInput,
                  fmt::format("the header differs from that of {} (a different flexhex "
                              "version or options?): refusing to merge",
                              inputs.front().string()),
                  {input.string(), 1});
    }
    for (std::size_t k = 1; k < records.size(); ++k) {
      const CsvRecord& r = records[k];
      std::size_t row = 0, of = 0;
      if (r.fields.size() < 2 || !parseCount(r.fields[0], row) || !parseCount(r.fields[1], of))
        throw Error(ErrorCode::kInvalidInput, "row and grid_rows must be non-negative integers",
                    {input.string(), r.line});
      if (gridRows == 0) {
        gridRows = of;
        gridRowsFrom = input;
      } else if (of != gridRows) {
        throw Error(ErrorCode::kInvalidInput,
                    fmt::format("a row of a grid of {} rows, but {} has a grid of {}: shards of "
                                "different runs",
                                of, gridRowsFrom.string(), gridRows),
                    {input.string(), r.line});
      }
      if (row >= of)
        throw Error(ErrorCode::kInvalidInput,
                    fmt::format("row {} is outside its grid of {} rows", row, of),
                    {input.string(), r.line});
      const auto [it, inserted] = rows.emplace(row, Placed{r.text, input, r.line});
      if (!inserted)
        throw Error(ErrorCode::kInvalidInput,
                    fmt::format("row {} is also in {} (line {}): a shard given twice, or "
                                "overlapping shards",
                                row, it->second.file.string(), it->second.line),
                    {input.string(), r.line});
    }
  }
  if (rows.empty())
    throw Error(ErrorCode::kInvalidInput, "--merge: the files have no rows (only headers)");
  if (rows.size() != gridRows) {
    std::vector<std::size_t> missing;
    for (std::size_t r = 0; r < gridRows && missing.size() < 10; ++r)
      if (!rows.count(r)) missing.push_back(r);
    throw Error(ErrorCode::kInvalidInput,
                fmt::format("--merge: {} of the grid's {} rows are missing (a shard not given or "
                            "not finished?), first: {}",
                            gridRows - rows.size(), gridRows, fmt::join(missing, ", ")));
  }
  io::writeFileAtomically(output, [&](std::ostream& out) {
    out << header << '\n';
    for (const auto& [row, placed] : rows) out << placed.text << '\n';
  });
  return rows.size();
}

}  // namespace flexhex::cli
