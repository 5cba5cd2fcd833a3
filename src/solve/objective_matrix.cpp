#include "flexhex/solve/detail/objective_matrix.hpp"

#include <vector>

#include "normalized_program.hpp"

namespace flexhex::solve {

ObjectiveMatrix objectiveMatrix(const IntegerProgram& program) {
  const detail::NormalizedProgram p = detail::normalize(program);
  const auto n = static_cast<Eigen::Index>(p.numVars);
  ObjectiveMatrix out;
  out.linear = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Triplet<double>> entries;
  for (const detail::Form& form : p.forms) {
    // w (aᵀx − t)² = xᵀ(w a aᵀ)x − 2 w t aᵀx + w t².
    for (const detail::Term& a : form.terms) {
      for (const detail::Term& b : form.terms)
        entries.emplace_back(static_cast<Eigen::Index>(a.var), static_cast<Eigen::Index>(b.var),
                             form.weight * static_cast<double>(a.coeff * b.coeff));
      out.linear[static_cast<Eigen::Index>(a.var)] +=
          -2.0 * form.weight * form.target * static_cast<double>(a.coeff);
    }
    out.constant += form.weight * form.target * form.target;
  }
  out.quadratic.resize(n, n);
  out.quadratic.setFromTriplets(entries.begin(), entries.end());
  out.quadratic.makeCompressed();
  return out;
}

}  // namespace flexhex::solve
