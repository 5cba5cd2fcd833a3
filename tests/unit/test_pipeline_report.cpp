// The library's JSON reports (pipeline/report.hpp, pipeline/map_info.hpp) and the mode names
// (quant/quantize.hpp), which the CLI and the Python module share.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "flexhex/flexhex.hpp"

namespace {

using namespace flexhex;

mesh::SeamlessMap prism3() {
  generate::PrismOptions o;
  o.valence = 3;
  o.withWalls = true;
  o.withFeatures = true;
  return generate::singularPrism(o);
}

TEST(PipelineReport, HexMeshReportDescribesTheResult) {
  const pipeline::Prepared p = pipeline::prepare(prism3());
  pipeline::HexMeshOptions o;
  o.quantize.mode = quant::SingularityMode::kFlexible;
  o.quantize.targetHexes = 0.01;  // one hex (test_pipeline.cpp)
  const pipeline::HexMeshResult r = pipeline::makeHexMesh(p, o);
  const pipeline::Json j = pipeline::hexMeshReport(p, o, r, {"in.hexex", std::nullopt, 0, 1.5});
  EXPECT_EQ(j["file"], "in.hexex");
  EXPECT_TRUE(j["output"].is_null());
  EXPECT_EQ(j["mode"], "flexible");
  EXPECT_EQ(j["objective_kind"], "arc");
  EXPECT_EQ(j["hexes"], 1);
  EXPECT_EQ(j["hexes"], r.mesh.mesh.numHexes());
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_EQ(j["verified"], true);
  EXPECT_EQ(j["valid"], r.valid());
  EXPECT_DOUBLE_EQ(j["quality"]["min_scaled_jacobian"].get<double>(), r.quality.minScaledJacobian);
  EXPECT_EQ(j["jacobian_certificate"]["certified"], 1);
  EXPECT_EQ(j["seconds"]["total"], 1.5);
  EXPECT_EQ(j["traced"], false);
  // An invalid result says so, and a written file is named.
  o.minQuality = 0.9;
  const pipeline::HexMeshResult strict = pipeline::makeHexMesh(p, o);
  const pipeline::Json js =
      pipeline::hexMeshReport(p, o, strict, {"in.hexex", std::string("out.vtk"), 0, 0});
  EXPECT_EQ(js["valid"], false);
  EXPECT_EQ(js["below_min_quality"], 1);
  EXPECT_EQ(js["min_quality"], 0.9);
  EXPECT_EQ(js["output"], "out.vtk");
}

TEST(PipelineReport, CoarsestThroughTheJobIsVerified) {
  // makeHexMesh sets the verifier as accept test itself when the caller gave none.
  const pipeline::Prepared p = pipeline::prepare(prism3());
  pipeline::HexMeshOptions o;
  o.quantize.mode = quant::SingularityMode::kFlexible;
  o.quantize.coarsest = true;
  ASSERT_FALSE(o.quantize.accept);
  const pipeline::HexMeshResult r = pipeline::makeHexMesh(p, o);
  EXPECT_TRUE(r.verification.ok());
  EXPECT_EQ(r.quantization.hexes, 1);
  ASSERT_EQ(r.quantization.coarsestRuns.size(), quant::kCoarsestTargets.size());
}

TEST(PipelineReport, InfoReportOfAGeneratedPrism) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("flexhex_info_report_" + std::to_string(::getpid()) + ".hexex");
  io::writeHexex(prism3(), path);
  const pipeline::MapInfo info = pipeline::describeMap(path);
  const pipeline::Json j = pipeline::infoReport(info, "prism.hexex", 0.25);
  std::filesystem::remove(path);
  EXPECT_EQ(j["file"], "prism.hexex");
  EXPECT_EQ(j["tets"], info.map.mesh.numTets());
  EXPECT_EQ(j["blocks_from_walls"], 3);
  EXPECT_GT(j["singular_edges"]["interior"]["-1"].get<long>(), 0);
  EXPECT_FALSE(j["singular_edges"]["interior"].contains("+1"));
  EXPECT_EQ(j["aligned"], true);
  EXPECT_EQ(j["exactly_seamless"], true);
  EXPECT_EQ(j["seconds"]["total"], 0.25);
  EXPECT_EQ(pipeline::indexKey(1), "+1");
  EXPECT_EQ(pipeline::indexKey(-2), "-2");
  EXPECT_EQ(pipeline::indexKey(0), "0");
}

TEST(PipelineReport, DescribeMapOfAMissingFileIsAnIoError) {
  try {
    (void)pipeline::describeMap("/nonexistent/missing.hexex");
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.code(), core::ErrorCode::kIo);
  }
}

}  // namespace
