#include "flexhex/core/common_denominator.hpp"

namespace flexhex::core {

void CommonDenominator::assign(std::span<const Rational* const> values) {
  if (nums_.size() < values.size()) nums_.resize(values.size());
  if (values.empty()) {
    den_ = 1;
    return;
  }
  mpz_set(den_.get_mpz_t(), values[0]->get_den_mpz_t());
  for (std::size_t i = 1; i < values.size(); ++i) {
    const mpz_srcptr d = values[i]->get_den_mpz_t();
    // Usually equal, a divisor or a multiple (dyadics; 2^a·q and 2^b·q for one chart's q): no
    // gcd needed then.
    if (mpz_divisible_p(den_.get_mpz_t(), d) != 0) continue;
    if (mpz_divisible_p(d, den_.get_mpz_t()) != 0) {
      mpz_set(den_.get_mpz_t(), d);
    } else {
      mpz_lcm(den_.get_mpz_t(), den_.get_mpz_t(), d);
    }
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    const mpz_srcptr d = values[i]->get_den_mpz_t();
    mpz_ptr n = nums_[i].get_mpz_t();
    if (mpz_cmp(d, den_.get_mpz_t()) == 0) {
      mpz_set(n, values[i]->get_num_mpz_t());
    } else {
      mpz_divexact(factor_.get_mpz_t(), den_.get_mpz_t(), d);
      mpz_mul(n, values[i]->get_num_mpz_t(), factor_.get_mpz_t());
    }
  }
}

Rational makeRational(const mpz_class& num, const mpz_class& den) {
  Rational q;
  mpz_set(q.get_num_mpz_t(), num.get_mpz_t());
  mpz_set(q.get_den_mpz_t(), den.get_mpz_t());
  q.canonicalize();
  return q;
}

}  // namespace flexhex::core
