#pragma once
/// Rationals brought to one denominator: integer arithmetic on the numerators replaces
/// rational arithmetic (no gcd and no allocation per operation) in hot exact predicates whose
/// values are not small dyadics (core/dyadic.hpp). Exact for every input.

#include <cstddef>
#include <span>
#include <vector>

#include "flexhex/core/rational.hpp"

namespace flexhex::core {

/// values[i] = num(i) / den() with den() the least common multiple of the denominators.
/// Keeps its integers between calls, so a reused instance stops allocating once its numbers
/// have reached their size.
class CommonDenominator {
 public:
  void assign(std::span<const Rational* const> values);
  [[nodiscard]] const mpz_class& num(std::size_t i) const { return nums_[i]; }
  [[nodiscard]] const mpz_class& den() const { return den_; }

 private:
  std::vector<mpz_class> nums_;
  mpz_class den_, factor_;
};

/// num / den in lowest terms (den > 0).
Rational makeRational(const mpz_class& num, const mpz_class& den);

}  // namespace flexhex::core
