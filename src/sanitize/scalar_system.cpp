#include "scalar_system.hpp"

#include <algorithm>
#include <map>

#include "flexhex/core/error.hpp"

namespace flexhex::sanitize::detail {

LinearForm LinearForm::plus(const LinearForm& other, const Rational& coefficient) const {
  if (other.terms_.empty() || coefficient == 0) return *this;
  LinearForm out;
  out.terms_.reserve(terms_.size() + other.terms_.size());
  std::size_t i = 0, j = 0;
  while (i < terms_.size() || j < other.terms_.size()) {
    if (j == other.terms_.size() ||
        (i < terms_.size() && terms_[i].first < other.terms_[j].first)) {
      out.terms_.push_back(terms_[i++]);
    } else if (i == terms_.size() || other.terms_[j].first < terms_[i].first) {
      out.terms_.emplace_back(other.terms_[j].first, coefficient * other.terms_[j].second);
      ++j;
    } else {
      Rational c = terms_[i].second + coefficient * other.terms_[j].second;
      if (c != 0) out.terms_.emplace_back(terms_[i].first, std::move(c));
      ++i;
      ++j;
    }
  }
  return out;
}

LinearForm LinearForm::scaled(const Rational& coefficient) const {
  LinearForm out;
  if (coefficient == 0) return out;
  out.terms_ = terms_;
  for (auto& t : out.terms_) t.second *= coefficient;
  return out;
}

Rational LinearForm::coefficient(std::uint32_t var) const {
  const auto it = std::lower_bound(terms_.begin(), terms_.end(), var,
                                   [](const auto& t, std::uint32_t v) { return t.first < v; });
  return it != terms_.end() && it->first == var ? it->second : Rational(0);
}

Rational LinearForm::evaluate(const std::vector<Rational>& values) const {
  Rational s(0);
  for (const auto& [v, c] : terms_) s += c * values[v];
  return s;
}

double LinearForm::evaluate(const std::vector<double>& values) const {
  double s = 0;
  for (const auto& [v, c] : terms_) s += c.get_d() * values[v];
  return s;
}

AffineUnionFind::AffineUnionFind(std::size_t n) : parent_(n), sign_(n, 1), offset_(n), rank_(n, 0) {
  for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
}

AffineUnionFind::Found AffineUnionFind::find(std::uint32_t i) {
  path_.clear();
  std::uint32_t r = i;
  while (parent_[r] != r) {
    path_.push_back(r);
    r = parent_[r];
  }
  // Compress from the node next to the root outwards, so each parent is already direct.
  for (std::size_t k = path_.size(); k-- > 0;) {
    const std::uint32_t node = path_[k];
    const std::uint32_t p = parent_[node];
    if (p == r) continue;
    // x_node = s_n x_p + L_n and x_p = s_p x_r + L_p.
    offset_[node] = offset_[node].plus(offset_[p], Rational(sign_[node]));
    sign_[node] = static_cast<std::int8_t>(sign_[node] * sign_[p]);
    parent_[node] = r;
  }
  return {r, i == r ? 1 : sign_[i], &offset_[i]};
}

const LinearForm* AffineUnionFind::pin(std::uint32_t root) const {
  const auto it = pins_.find(root);
  return it == pins_.end() ? nullptr : &it->second;
}

void AffineUnionFind::addPin(std::uint32_t root, LinearForm value) {
  const auto [it, inserted] = pins_.try_emplace(root, value);
  if (!inserted) {
    LinearForm eq = it->second.plus(value, Rational(-1));
    if (!eq.isZero()) equations_.push_back(std::move(eq));
  }
}

void AffineUnionFind::unite(std::uint32_t a, std::uint32_t b, int sign, const LinearForm& offset) {
  const Found fa = find(a);
  const int sa = fa.sign;
  const LinearForm la = a == fa.root ? LinearForm() : *fa.offset;
  const Found fb = find(b);
  const int sb = fb.sign;
  const LinearForm& lb = b == fb.root ? LinearForm() : *fb.offset;
  // sa·x_ra + La = sign·(sb·x_rb + Lb) + L  ⇒  x_ra = σ·x_rb + M.
  const int sigma = sa * sign * sb;
  const LinearForm m = lb.scaled(Rational(sign)).plus(offset, 1).plus(la, -1).scaled(Rational(sa));
  const std::uint32_t ra = fa.root, rb = fb.root;
  if (ra == rb) {
    if (sigma == 1) {
      if (!m.isZero()) equations_.push_back(m);
    } else {
      addPin(ra, m.scaled(Rational(1, 2)));
    }
    return;
  }
  if (rank_[ra] <= rank_[rb]) {
    parent_[ra] = rb;
    sign_[ra] = static_cast<std::int8_t>(sigma);
    offset_[ra] = m;
    if (rank_[ra] == rank_[rb]) ++rank_[rb];
    if (auto it = pins_.find(ra); it != pins_.end()) {
      LinearForm moved = it->second.plus(m, -1).scaled(Rational(sigma));  // x_rb = σ(P − M)
      pins_.erase(it);
      addPin(rb, std::move(moved));
    }
  } else {
    parent_[rb] = ra;
    sign_[rb] = static_cast<std::int8_t>(sigma);
    offset_[rb] = m.scaled(Rational(-sigma));  // x_rb = σ·x_ra − σ·M
    if (auto it = pins_.find(rb); it != pins_.end()) {
      LinearForm moved = it->second.scaled(Rational(sigma)).plus(m, 1);  // x_ra = σP + M
      pins_.erase(it);
      addPin(ra, std::move(moved));
    }
  }
}

Eliminator::Eliminator(std::size_t numUnknowns)
    : pivot_(numUnknowns, 0),
      expr_(numUnknowns),
      occurs_(numUnknowns),
      scratch_(numUnknowns),
      inScratch_(numUnknowns, 0) {}

LinearForm Eliminator::reduce(const LinearForm& f) {
  // Dense scratch accumulator: one pass over the terms of the substituted expressions.
  touched_.clear();
  auto accumulate = [&](std::uint32_t v, const Rational& c) {
    if (!inScratch_[v]) {
      inScratch_[v] = 1;
      scratch_[v] = c;
      touched_.push_back(v);
    } else {
      scratch_[v] += c;
    }
  };
  for (const auto& [v, c] : f.terms()) {
    if (pivot_[v]) {
      for (const auto& [w, d] : expr_[v].terms()) accumulate(w, c * d);
    } else {
      accumulate(v, c);
    }
  }
  std::sort(touched_.begin(), touched_.end());
  LinearForm out;
  for (std::uint32_t v : touched_) {
    inScratch_[v] = 0;
    if (scratch_[v] != 0) out.pushBack(v, scratch_[v]);
  }
  return out;
}

void Eliminator::add(const LinearForm& equation) {
  const LinearForm e = reduce(equation);
  if (e.isZero()) return;
  // Prefer a unit coefficient (keeps numbers small), then the unknown in the fewest pivot
  // expressions (less fill-in).
  std::size_t pick = 0;
  bool unit = false;
  for (std::size_t k = 0; k < e.terms().size(); ++k) {
    const bool u = abs(e.terms()[k].second) == 1;
    const std::size_t occ = occurs_[e.terms()[k].first].size();
    if ((u && !unit) || (u == unit && occ < occurs_[e.terms()[pick].first].size())) {
      pick = k;
      unit = unit || u;
    }
  }
  const std::uint32_t p = e.terms()[pick].first;
  const Rational cp = e.terms()[pick].second;
  // cp·p + rest = 0  ⇒  p = −rest / cp.
  const LinearForm value = e.plus(LinearForm::unknown(p), -cp).scaled(Rational(-1) / cp);
  for (std::uint32_t q : occurs_[p]) {
    if (!pivot_[q]) continue;
    const Rational d = expr_[q].coefficient(p);
    if (d == 0) continue;
    expr_[q] = expr_[q].plus(LinearForm::unknown(p), -d).plus(value, d);
    for (const auto& term : value.terms()) occurs_[term.first].push_back(q);
  }
  occurs_[p].clear();
  pivot_[p] = 1;
  expr_[p] = value;
  for (const auto& term : value.terms()) occurs_[term.first].push_back(p);
  ++rank_;
}

std::vector<Rational> Eliminator::solve(const std::vector<Rational>& freeValues) const {
  core::require(freeValues.size() == pivot_.size(), "sanitize: one value per unknown");
  std::vector<Rational> out = freeValues;
  for (std::size_t v = 0; v < pivot_.size(); ++v)
    if (pivot_[v]) out[v] = expr_[v].evaluate(freeValues);  // free unknowns only
  return out;
}

}  // namespace flexhex::sanitize::detail
