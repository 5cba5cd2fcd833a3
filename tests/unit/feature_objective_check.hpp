#pragma once
// The solver's form of the feature objective checked against its direct evaluation (shared by
// the feature-objective unit tests).

#include <gtest/gtest.h>

#include "flexhex/quant/feature_objective.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/solve/integer_program.hpp"

namespace flexhex::testsupport {

/// The quadratic forms the solver gets reproduce d_feature + λ·d_arc at q.
inline void expectFormsReproduceObjective(const quant::FeatureObjective& fo,
                                          const quant::ArcLengths& ell,
                                          const quant::Quantization& q) {
  solve::IntegerProgram prog;
  prog.numVars = ell.size();
  prog.objective = quant::featureForms(fo, ell);
  EXPECT_NEAR(solve::evaluate(prog, quant::values(q)),
              quant::featureDistortion(fo, ell, q) + fo.lambda * quant::arcDistortion(ell, q),
              1e-9);
}

}  // namespace flexhex::testsupport
