// Progress events for long runs (progress.hpp).
#include "flexhex/core/progress.hpp"

#include <exception>

namespace flexhex::core {

ProgressStage::ProgressStage(const ProgressSink& sink, std::string_view stage)
    : sink_(sink), stage_(stage), exceptions_(std::uncaught_exceptions()) {
  if (sink_) sink_({ProgressEvent::Kind::kStageStart, stage_, 0, {}});
}

ProgressStage::~ProgressStage() {
  // A stage left by an exception did not end; its error is reported instead. A sink that
  // throws here would terminate: sinks must not throw.
  if (sink_ && std::uncaught_exceptions() == exceptions_)
    sink_({ProgressEvent::Kind::kStageEnd, stage_, watch_.seconds(), {}});
}

void ProgressStage::iteration(std::string_view detail) const {
  reportIteration(sink_, stage_, detail, watch_.seconds());
}

void reportIteration(const ProgressSink& sink, std::string_view stage, std::string_view detail,
                     double seconds) {
  if (sink) sink({ProgressEvent::Kind::kIteration, stage, seconds, detail});
}

}  // namespace flexhex::core
