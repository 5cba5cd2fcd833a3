#pragma once
/// Progress of long runs through a callback the caller sets (the library never prints): a
/// stage starts, a stage ends (with its seconds), an iteration inside a stage happened (the
/// lazy loop's). The CLI prints these on stderr (`--quiet` off); library users pass their own.

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "flexhex/core/stopwatch.hpp"

namespace flexhex::core {

struct ProgressEvent {
  enum class Kind : std::uint8_t { kStageStart, kStageEnd, kIteration };
  Kind kind = Kind::kStageStart;
  /// "read", "analysis", "sanitize", "trace", "tmesh", "quantize", "verify", "place",
  /// "improve", "certify" (pipeline/hex_mesh_job.hpp), or a caller's own.
  std::string_view stage;
  double seconds = 0;       ///< kStageEnd: the stage's duration; kIteration: since it started
  std::string_view detail;  ///< kIteration: what happened, e.g. "lazy iteration 3: …"
};

/// Called from the thread that runs the job; an empty function reports nothing.
using ProgressSink = std::function<void(const ProgressEvent&)>;

/// Reports a stage's start when constructed and its end, with the seconds, when destroyed —
/// unless an exception is unwinding (a failed stage reports no end; the error says why).
class ProgressStage {
 public:
  ProgressStage(const ProgressSink& sink, std::string_view stage);
  ~ProgressStage();
  ProgressStage(const ProgressStage&) = delete;
  ProgressStage& operator=(const ProgressStage&) = delete;
  /// An iteration inside the stage (seconds since the stage started).
  void iteration(std::string_view detail) const;

 private:
  const ProgressSink& sink_;
  std::string stage_;
  Stopwatch watch_;
  int exceptions_;
};

/// A kIteration event on `sink` (if set), `seconds` as given.
void reportIteration(const ProgressSink& sink, std::string_view stage, std::string_view detail,
                     double seconds);

}  // namespace flexhex::core
