// Coarsest restarts (QuantizeOptions::coarsestRestarts, issue #13): on s11c_cube_cyl every
// target of the coarsest sweep ends at 11 flexible hexes — with the feature objective a layout
// that meshes only barely (min scaled Jacobian 0.02), with the arc objective one that does not
// (docs/results/coarsest.md); an arc-objective loop with jittered targets ends at 10 hexes that
// mesh well as they are, for either objective. Restarts only replace the sweep's result with
// strictly fewer verified hexes.
#include <gtest/gtest.h>

#include <string>

#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "flexhex/quant/quantize.hpp"
#include "sample_files.hpp"

namespace {

using namespace flexhex;

pipeline::HexMeshResult coarsestMesh(const pipeline::Prepared& in, int restarts,
                                     quant::ObjectiveKind objective) {
  pipeline::HexMeshOptions o;
  o.quantize.mode = quant::SingularityMode::kFlexible;
  o.quantize.objective = objective;
  o.quantize.coarsest = true;
  o.quantize.coarsestRestarts = restarts;
  o.meshabilityRetries = 0;  // the layout as the quantization returns it
  o.measureSurfaceDistance = false;
  return pipeline::makeHexMesh(in, o);
}

TEST(QuantizeCubeCyl, RestartFindsAMeshableTenHexLayout) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  const pipeline::Prepared in =
      pipeline::prepare(testdata::dataDir() / "samples" / "hexme/s11c_cube_cyl.hexex");
  const pipeline::HexMeshResult sweep = coarsestMesh(in, 0, quant::ObjectiveKind::kFeature);
  EXPECT_EQ(sweep.quantization.hexes, 11);
  EXPECT_EQ(sweep.quantization.coarsestRestarts, 0);
  for (quant::ObjectiveKind objective :
       {quant::ObjectiveKind::kFeature, quant::ObjectiveKind::kArc}) {
    SCOPED_TRACE(std::string(quant::toString(objective)));
    const pipeline::HexMeshResult r = coarsestMesh(in, -1, objective);  // the default restarts
    EXPECT_EQ(r.quantization.hexes, 10);
    EXPECT_NE(r.quantization.coarsestRestartTaken, 0U);
    EXPECT_TRUE(r.verification.ok());
    EXPECT_TRUE(r.valid()) << "min scaled Jacobian " << r.quality.minScaledJacobian;
    EXPECT_GT(r.quality.minScaledJacobian, 0.3);
    EXPECT_GT(r.quality.minScaledJacobian, sweep.quality.minScaledJacobian);
  }
}

}  // namespace
