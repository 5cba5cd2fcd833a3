// Quantization options (issue #14 item 2): modes, objectives and solvers are named in one
// list, the solver is an enum, and the solvers' own options reach them through
// quant::quantize.
#include <gtest/gtest.h>

#include "flexhex/core/error.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "flexhex/quant/quantize.hpp"

namespace {

using namespace flexhex;

TEST(QuantizeOptionNames, RoundTripAndUnknownNames) {
  for (const std::string& name : quant::solverNames())
    EXPECT_EQ(quant::toString(quant::parseSolver(name).value()), name);
  for (const std::string& name : quant::singularityModeNames())
    EXPECT_EQ(quant::toString(quant::parseSingularityMode(name).value()), name);
  for (const std::string& name : quant::objectiveNames())
    EXPECT_EQ(quant::toString(quant::parseObjective(name).value()), name);
  EXPECT_EQ(quant::solverNames(), (std::vector<std::string>{"auto", "isp", "exact", "brute"}));
  EXPECT_FALSE(quant::parseSolver("cplex").has_value());
  EXPECT_FALSE(quant::parseSingularityMode("Fixed").has_value());
  EXPECT_FALSE(quant::parseObjective("").has_value());
}

pipeline::Prepared prism() {
  generate::PrismOptions p;
  p.valence = 3;
  p.withWalls = true;
  return pipeline::prepare(generate::singularPrism(p));
}

core::ErrorCode errorCodeOf(const pipeline::Prepared& p, const quant::QuantizeOptions& o) {
  try {
    (void)quant::quantize(p.map, p.tm, o);
  } catch (const core::Error& e) {
    return e.code();
  }
  return core::ErrorCode::kInternal;  // "no error"
}

TEST(QuantizeOptionNames, SolverKindIsReportedByName) {
  const pipeline::Prepared p = prism();
  quant::QuantizeOptions o;
  o.targetHexes = 20;
  for (quant::SolverKind kind : {quant::SolverKind::kIsp, quant::SolverKind::kExact}) {
    o.solver = kind;
    EXPECT_EQ(quant::quantize(p.map, p.tm, o).solver, quant::toString(kind));
  }
}

// Invalid solver options are refused by the solver they belong to, so a refusal shows that
// they arrived; the other solver does not see them.
TEST(QuantizeOptionNames, SolverOptionsReachTheSolvers) {
  const pipeline::Prepared p = prism();
  quant::QuantizeOptions badIsp;
  badIsp.targetHexes = 20;
  badIsp.isp.weightLow = -1;
  badIsp.solver = quant::SolverKind::kIsp;
  EXPECT_EQ(errorCodeOf(p, badIsp), core::ErrorCode::kInvalidArgument);
  badIsp.solver = quant::SolverKind::kExact;
  EXPECT_NO_THROW((void)quant::quantize(p.map, p.tm, badIsp));

  quant::QuantizeOptions badExact;
  badExact.targetHexes = 20;
  badExact.exact.heuristicTimeFraction = 2;
  badExact.solver = quant::SolverKind::kExact;
  EXPECT_EQ(errorCodeOf(p, badExact), core::ErrorCode::kInvalidArgument);
  badExact.solver = quant::SolverKind::kAuto;  // auto runs the exact solver first
  EXPECT_EQ(errorCodeOf(p, badExact), core::ErrorCode::kInvalidArgument);
  badExact.solver = quant::SolverKind::kIsp;
  EXPECT_NO_THROW((void)quant::quantize(p.map, p.tm, badExact));
}

}  // namespace
