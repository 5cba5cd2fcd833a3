#include "flexhex/solve/integer_program.hpp"

#include <cmath>
#include <string>

#include "flexhex/core/error.hpp"

namespace flexhex::solve {
namespace {

[[noreturn]] void invalid(const std::string& what) {
  throw core::Error(core::ErrorCode::kInvalidArgument, "integer program: " + what);
}

void checkTerms(const std::vector<LinearTerm>& terms, std::size_t numVars,
                const std::string& owner) {
  for (const LinearTerm& t : terms)
    if (t.var >= numVars)
      invalid(owner + " refers to variable " + std::to_string(t.var) + " but numVars is " +
              std::to_string(numVars));
}

void checkSize(const IntegerProgram& program, const std::vector<long>& x) {
  if (x.size() != program.numVars)
    invalid("point has " + std::to_string(x.size()) + " entries, numVars is " +
            std::to_string(program.numVars));
}

/// Σ coeff·x in integers; the caller has validated the variable indices.
long long activity(const std::vector<LinearTerm>& terms, const std::vector<long>& x) {
  long long sum = 0;
  for (const LinearTerm& t : terms)
    sum += static_cast<long long>(t.coeff) * static_cast<long long>(x[t.var]);
  return sum;
}

}  // namespace

std::string_view toString(RowSense sense) {
  switch (sense) {
    case RowSense::kEqual:
      return "=";
    case RowSense::kGreaterEqual:
      return ">=";
  }
  return "?";
}

void validate(const IntegerProgram& program) {
  const std::size_t n = program.numVars;
  for (std::size_t r = 0; r < program.rows.size(); ++r)
    checkTerms(program.rows[r].terms, n, "row " + std::to_string(r));
  for (std::size_t k = 0; k < program.objective.size(); ++k) {
    const SquaredForm& form = program.objective[k];
    checkTerms(form.terms, n, "form " + std::to_string(k));
    if (!std::isfinite(form.weight) || form.weight <= 0)
      invalid("form " + std::to_string(k) + " has weight " + std::to_string(form.weight) +
              " (must be finite and > 0)");
    if (!std::isfinite(form.target))
      invalid("form " + std::to_string(k) + " has a non-finite target");
  }
  if (!program.varTarget.empty()) {
    if (program.varTarget.size() != n)
      invalid("varTarget has " + std::to_string(program.varTarget.size()) +
              " entries, numVars is " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(program.varTarget[i]))
        invalid("varTarget[" + std::to_string(i) + "] is not finite");
  }
  if (!program.upper.empty()) {
    if (program.upper.size() != n)
      invalid("upper has " + std::to_string(program.upper.size()) + " entries, numVars is " +
              std::to_string(n));
    for (std::size_t i = 0; i < n; ++i)
      if (program.upper[i] < 0)
        invalid("upper[" + std::to_string(i) + "] = " + std::to_string(program.upper[i]) +
                " is negative");
  }
}

double evaluate(const IntegerProgram& program, const std::vector<long>& x) {
  checkSize(program, x);
  double sum = 0;
  for (std::size_t k = 0; k < program.objective.size(); ++k) {
    const SquaredForm& form = program.objective[k];
    checkTerms(form.terms, program.numVars, "form " + std::to_string(k));
    const double residual = static_cast<double>(activity(form.terms, x)) - form.target;
    sum += form.weight * residual * residual;
  }
  return sum;
}

std::string firstViolation(const IntegerProgram& program, const std::vector<long>& x) {
  checkSize(program, x);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] < 0) return "x[" + std::to_string(i) + "] = " + std::to_string(x[i]) + " < 0";
    if (!program.upper.empty() && x[i] > program.upper[i])
      return "x[" + std::to_string(i) + "] = " + std::to_string(x[i]) + " > upper " +
             std::to_string(program.upper[i]);
  }
  for (std::size_t r = 0; r < program.rows.size(); ++r) {
    const LinearRow& row = program.rows[r];
    checkTerms(row.terms, program.numVars, "row " + std::to_string(r));
    const long long lhs = activity(row.terms, x);
    const bool ok = row.sense == RowSense::kEqual ? lhs == row.rhs : lhs >= row.rhs;
    if (!ok)
      return "row " + std::to_string(r) + ": " + std::to_string(lhs) + " " +
             std::string(toString(row.sense)) + " " + std::to_string(row.rhs) + " is violated";
  }
  return {};
}

bool isFeasible(const IntegerProgram& program, const std::vector<long>& x) {
  return firstViolation(program, x).empty();
}

}  // namespace flexhex::solve
