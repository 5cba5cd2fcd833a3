#pragma once
/// Internal: the objective at a current integer point, kept incrementally (form values as
/// integers), with the per-variable derivative information ISP uses for ordering and weights.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "normalized_program.hpp"

namespace flexhex::solve::detail {

/// x[var] += delta.
struct Change {
  std::uint32_t var = 0;
  long delta = 0;
};

class ObjectiveState {
 public:
  ObjectiveState(const NormalizedProgram& program, std::vector<long> x);

  [[nodiscard]] const std::vector<long>& x() const { return x_; }
  /// Σ weight·(value − target)², summed freshly from the integer form values on every apply().
  [[nodiscard]] double value() const { return value_; }

  /// ∂f/∂x_j = 2 Σ_k w_k c_kj (v_k − t_k).
  [[nodiscard]] double gradient(std::uint32_t var) const;
  /// ½ ∂²f/∂x_j² = Σ_k w_k c_kj²; an isolated step x_j ± 1 changes f by curvature ± gradient.
  [[nodiscard]] double curvature(std::uint32_t var) const { return curvature_[var]; }
  /// The minimiser of f over real x_j with the others fixed; x_j itself if curvature is 0.
  [[nodiscard]] double singleVariableOptimum(std::uint32_t var) const;

  /// f(x + changes) − f(x), computed on the forms the changes touch. `changes` must not repeat
  /// a variable.
  [[nodiscard]] double deltaFor(const std::vector<Change>& changes);
  /// x += changes and update the form values and value().
  void apply(const std::vector<Change>& changes);

 private:
  [[nodiscard]] double contribution(std::size_t form, long value) const;
  void collect(const std::vector<Change>& changes);

  const NormalizedProgram* program_;
  std::vector<long> x_;
  std::vector<long> formValue_;
  std::vector<double> curvature_;
  double value_ = 0;
  // Scratch for deltaFor/apply: per-form pending change and the list of touched forms.
  std::vector<long> pending_;
  std::vector<std::uint32_t> touched_;
};

}  // namespace flexhex::solve::detail
