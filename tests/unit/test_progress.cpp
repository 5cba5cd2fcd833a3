// Progress events (core/progress.hpp) from the pipeline: every stage starts and ends in order,
// lazy iterations are reported as they happen, a failed stage reports no end, and an empty
// sink reports nothing (issue #14 item 6).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "flexhex/core/progress.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"

namespace {

using namespace flexhex;
using Kind = core::ProgressEvent::Kind;

struct Recorded {
  Kind kind;
  std::string stage, detail;
  double seconds;
};

core::ProgressSink recorder(std::vector<Recorded>& out) {
  return [&out](const core::ProgressEvent& e) {
    out.push_back({e.kind, std::string(e.stage), std::string(e.detail), e.seconds});
  };
}

TEST(Progress, StageReportsStartAndEndWithSeconds) {
  std::vector<Recorded> events;
  const core::ProgressSink sink = recorder(events);
  {
    const core::ProgressStage stage(sink, "work");
    stage.iteration("step 1");
  }
  ASSERT_EQ(events.size(), 3U);
  EXPECT_EQ(events[0].kind, Kind::kStageStart);
  EXPECT_EQ(events[1].kind, Kind::kIteration);
  EXPECT_EQ(events[1].detail, "step 1");
  EXPECT_EQ(events[2].kind, Kind::kStageEnd);
  EXPECT_EQ(events[2].stage, "work");
  EXPECT_GE(events[2].seconds, 0.0);
}

TEST(Progress, FailedStageReportsNoEnd) {
  std::vector<Recorded> events;
  const core::ProgressSink sink = recorder(events);
  try {
    const core::ProgressStage stage(sink, "doomed");
    throw std::runtime_error("fails");
  } catch (const std::runtime_error&) {
  }
  ASSERT_EQ(events.size(), 1U);
  EXPECT_EQ(events[0].kind, Kind::kStageStart);
}

TEST(Progress, EmptySinkReportsNothing) {
  const core::ProgressSink none;
  const core::ProgressStage stage(none, "silent");
  stage.iteration("nothing");
  core::reportIteration(none, "silent", "nothing", 0);
  SUCCEED();
}

TEST(Progress, WholeJobReportsEveryStageInOrderAndTheLazyIterations) {
  generate::PrismOptions prism;
  prism.valence = 3;
  prism.withWalls = true;
  std::vector<Recorded> events;
  pipeline::PrepareOptions po;
  po.progress = recorder(events);
  const pipeline::Prepared p = pipeline::prepare(generate::singularPrism(prism), po);
  pipeline::HexMeshOptions o;
  o.quantize.targetHexes = 100;
  o.progress = recorder(events);
  const pipeline::HexMeshResult r = pipeline::makeHexMesh(p, o);
  ASSERT_TRUE(r.valid());

  std::vector<std::string> ended;
  std::vector<std::string> open;
  int lazy = 0;
  for (const Recorded& e : events) {
    if (e.kind == Kind::kStageStart) open.push_back(e.stage);
    if (e.kind == Kind::kStageEnd) {
      ASSERT_FALSE(open.empty()) << e.stage << " ended without a start";
      EXPECT_EQ(open.back(), e.stage);  // stages nest: the last one started ends first
      open.pop_back();
      ended.push_back(e.stage);
    }
    if (e.kind == Kind::kIteration) {
      EXPECT_EQ(e.stage, "quantize");
      EXPECT_EQ(open.back(), "quantize") << "an iteration outside its stage";
      if (e.detail.rfind("lazy iteration ", 0) == 0) ++lazy;
    }
  }
  EXPECT_TRUE(open.empty());
  const std::vector<std::string> expected{"analysis", "tmesh",   "quantize", "verify",
                                          "place",    "improve", "certify"};
  EXPECT_EQ(ended, expected);
  EXPECT_EQ(lazy, r.quantization.lazyIterations);
  EXPECT_GE(lazy, 1);
}

}  // namespace
