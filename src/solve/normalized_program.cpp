#include "normalized_program.hpp"

#include <algorithm>
#include <string>

#include "flexhex/core/error.hpp"

namespace flexhex::solve::detail {
namespace {

std::vector<Term> merge(const std::vector<LinearTerm>& terms) {
  std::vector<Term> out;
  out.reserve(terms.size());
  for (const LinearTerm& t : terms) out.push_back({t.var, t.coeff});
  std::sort(out.begin(), out.end(), [](const Term& a, const Term& b) { return a.var < b.var; });
  std::vector<Term> merged;
  merged.reserve(out.size());
  for (const Term& t : out) {
    if (!merged.empty() && merged.back().var == t.var)
      merged.back().coeff += t.coeff;
    else
      merged.push_back(t);
  }
  std::erase_if(merged, [](const Term& t) { return t.coeff == 0; });
  return merged;
}

}  // namespace

NormalizedProgram normalize(const IntegerProgram& program) {
  validate(program);
  NormalizedProgram out;
  out.numVars = program.numVars;
  out.rows.reserve(program.rows.size());
  for (const LinearRow& row : program.rows)
    out.rows.push_back({merge(row.terms), row.sense, row.rhs});
  out.forms.reserve(program.objective.size());
  for (const SquaredForm& form : program.objective)
    out.forms.push_back({merge(form.terms), form.target, form.weight});
  out.upper = program.upper.empty() ? std::vector<long>(program.numVars, kNoUpper) : program.upper;
  out.varTarget = program.varTarget;
  out.varForms.resize(program.numVars);
  for (std::size_t k = 0; k < out.forms.size(); ++k)
    for (const Term& t : out.forms[k].terms)
      out.varForms[t.var].push_back({static_cast<std::uint32_t>(k), t.coeff});
  return out;
}

std::vector<long> clampedStart(const NormalizedProgram& program, const std::vector<long>& point) {
  if (point.empty()) return std::vector<long>(program.numVars, 0);
  if (point.size() != program.numVars)
    throw core::Error(core::ErrorCode::kInvalidArgument,
                      "warm start has " + std::to_string(point.size()) + " entries, numVars is " +
                          std::to_string(program.numVars));
  std::vector<long> x(point);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], 0L, program.upper[i]);
  return x;
}

long activity(const std::vector<Term>& terms, const std::vector<long>& x) {
  long sum = 0;
  for (const Term& t : terms) sum += t.coeff * x[t.var];
  return sum;
}

bool satisfies(const NormalizedProgram& program, const std::vector<long>& x) {
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] < 0 || x[i] > program.upper[i]) return false;
  for (const Row& row : program.rows) {
    const long lhs = activity(row.terms, x);
    if (row.sense == RowSense::kEqual ? lhs != row.rhs : lhs < row.rhs) return false;
  }
  return true;
}

}  // namespace flexhex::solve::detail
