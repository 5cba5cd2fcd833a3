#pragma once
/// The objective of an IntegerProgram as a sparse PSD matrix plus linear term (paper eq. (8),
/// (10): d = (q − ℓ)ᵀ(F + λI)(q − ℓ) expands to qᵀQq + bᵀq + c). The SquaredForm list stays
/// the primary representation; this is for callers that want the matrix (e.g. a continuous
/// relaxation with Eigen). Needs Eigen in the includer's include path.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "flexhex/solve/integer_program.hpp"

namespace flexhex::solve {

/// evaluate(program, x) == xᵀ·quadratic·x + linear·x + constant (up to rounding).
struct ObjectiveMatrix {
  /// Q = Σ_k weight_k a_k a_kᵀ (a_k the coefficient vector of form k): numVars × numVars,
  /// symmetric, positive semidefinite, both triangles stored, compressed.
  Eigen::SparseMatrix<double> quadratic;
  /// b = −2 Σ_k weight_k target_k a_k.
  Eigen::VectorXd linear;
  /// c = Σ_k weight_k target_k².
  double constant = 0;
};

/// O(Σ_k |terms_k|²) time. Throws core::Error(kInvalidArgument) if the program is malformed.
ObjectiveMatrix objectiveMatrix(const IntegerProgram& program);

}  // namespace flexhex::solve
