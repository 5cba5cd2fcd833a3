#pragma once
// Shared pieces of the flexhex subcommands: exit codes, JSON output, option helpers.

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/core/progress.hpp"

namespace flexhex::cli {

using Json = nlohmann::ordered_json;

/// Documented in README.md ("Exit codes").
enum class ExitCode : int {
  kOk = 0,
  kUsage = 1,
  kIo = 2,
  kBadInput = 3,     ///< parse error or invalid mesh/map
  kNotSeamless = 4,  ///< not exactly seamless / not aligned
  kValidation = 5,   ///< a stage's output failed validation
  kUnsupported = 6,
  kInternal = 7,
  kOutOfMemory = 8,  ///< std::bad_alloc: the input or target needs more memory than available
};

ExitCode exitCodeFor(core::ErrorCode code);

/// A subcommand's body; returns the exit code.
using CommandBody = std::function<ExitCode()>;

/// Registers subcommands; each returns the body to run if it was selected.
void addInfoCommand(CLI::App& app, CommandBody& selected);
void addGenerateCommand(CLI::App& app, CommandBody& selected);
void addTMeshCommand(CLI::App& app, CommandBody& selected);
void addTraceCommand(CLI::App& app, CommandBody& selected);
void addQuantizeCommand(CLI::App& app, CommandBody& selected);
void addHexMeshCommand(CLI::App& app, CommandBody& selected);
void addSanitizeCommand(CLI::App& app, CommandBody& selected);
void addSubdivideCommand(CLI::App& app, CommandBody& selected);
/// `self` is the path of the running flexhex binary (bench runs it as a child process).
void addBenchCommand(CLI::App& app, CommandBody& selected, const std::string& self);

/// Absolute path of the running executable.
std::string selfPath(const char* argv0);

/// Grows the heap by 64 MiB up front and advises that range to use transparent huge pages
/// (heap_pages.cpp): small runs spent ~12% of their CPU time in page faults.
void adviseHeapHugePages();

/// Prints a JSON value (pretty) to stdout.
void printJson(const Json& j);

/// Registers `--quiet` (no progress lines on stderr) on a long-running command.
void addQuietFlag(CLI::App* cmd, bool& quiet);

/// The progress sink of a command: one stderr line per stage start and end (with seconds) and
/// per iteration, stamped with the seconds since flexhex started; empty if `quiet`. stdout
/// carries only results.
core::ProgressSink progressSink(bool quiet);

}  // namespace flexhex::cli
