#pragma once
// Internal to sanitize/: the exact scalar constraint system of sanitization.
//
// Scalars (corner coordinates) are related by x_a = ±x_b + L, where L is a homogeneous linear
// form in unknown translation components. All constraints of sanitization have this shape and
// none has a constant term, so the system below is homogeneous: it is always solvable, and
// the solution is fixed by choosing the free unknowns (near their estimates).

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "flexhex/core/rational.hpp"

namespace flexhex::sanitize::detail {

using core::Rational;

/// Σ coefficient · unknown, terms sorted by unknown, no zero coefficients.
class LinearForm {
 public:
  LinearForm() = default;
  static LinearForm unknown(std::uint32_t var) {
    LinearForm f;
    f.terms_.emplace_back(var, Rational(1));
    return f;
  }
  /// Appends a term; `var` must be larger than every unknown already present, c ≠ 0.
  void pushBack(std::uint32_t var, Rational c) { terms_.emplace_back(var, std::move(c)); }
  [[nodiscard]] bool isZero() const { return terms_.empty(); }
  [[nodiscard]] const std::vector<std::pair<std::uint32_t, Rational>>& terms() const {
    return terms_;
  }
  /// this + coefficient · other.
  [[nodiscard]] LinearForm plus(const LinearForm& other, const Rational& coefficient) const;
  [[nodiscard]] LinearForm scaled(const Rational& coefficient) const;
  /// The coefficient of `var` (0 if absent).
  [[nodiscard]] Rational coefficient(std::uint32_t var) const;
  [[nodiscard]] Rational evaluate(const std::vector<Rational>& values) const;
  [[nodiscard]] double evaluate(const std::vector<double>& values) const;

 private:
  std::vector<std::pair<std::uint32_t, Rational>> terms_;
};

/// Union-find over scalars with offsets x_i = sign_i · x_root + offset_i. Cycles that close
/// with sign +1 give equations offset = 0; cycles with sign −1 pin the root: x_root = L/2.
class AffineUnionFind {
 public:
  explicit AffineUnionFind(std::size_t n);

  /// Records x_a = sign · x_b + offset.
  void unite(std::uint32_t a, std::uint32_t b, int sign, const LinearForm& offset);

  struct Found {
    std::uint32_t root;
    int sign;
    const LinearForm* offset;  ///< valid until the next call
  };
  Found find(std::uint32_t i);

  [[nodiscard]] std::size_t size() const { return parent_.size(); }
  /// Pin of a root (x_root = form), or nullptr if the root is free.
  [[nodiscard]] const LinearForm* pin(std::uint32_t root) const;
  [[nodiscard]] std::size_t numPins() const { return pins_.size(); }
  /// Equations (form = 0) found so far; the caller takes them.
  std::vector<LinearForm>& equations() { return equations_; }

 private:
  void addPin(std::uint32_t root, LinearForm value);

  std::vector<std::uint32_t> parent_;
  std::vector<std::int8_t> sign_;
  std::vector<LinearForm> offset_;
  std::vector<std::uint32_t> rank_;
  std::unordered_map<std::uint32_t, LinearForm> pins_;
  std::vector<LinearForm> equations_;
  std::vector<std::uint32_t> path_;
};

/// Exact sparse Gaussian elimination of homogeneous equations: every pivot unknown is kept as
/// a linear form in free unknowns only (fully reduced).
class Eliminator {
 public:
  explicit Eliminator(std::size_t numUnknowns);
  void add(const LinearForm& equation);
  [[nodiscard]] std::size_t rank() const { return rank_; }
  [[nodiscard]] bool isPivot(std::uint32_t var) const { return pivot_[var] != 0; }
  /// Values of all unknowns: free ones from `freeValues`, pivots computed exactly.
  [[nodiscard]] std::vector<Rational> solve(const std::vector<Rational>& freeValues) const;

 private:
  LinearForm reduce(const LinearForm& f);

  std::vector<std::uint8_t> pivot_;
  std::vector<LinearForm> expr_;
  /// Pivots whose expression may contain an unknown (lazy: checked on use).
  std::vector<std::vector<std::uint32_t>> occurs_;
  std::size_t rank_ = 0;
  std::vector<Rational> scratch_;
  std::vector<std::uint8_t> inScratch_;
  std::vector<std::uint32_t> touched_;
};

}  // namespace flexhex::sanitize::detail
