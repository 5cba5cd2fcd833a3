#include "objective_state.hpp"

namespace flexhex::solve::detail {

ObjectiveState::ObjectiveState(const NormalizedProgram& program, std::vector<long> x)
    : program_(&program),
      x_(std::move(x)),
      formValue_(program.forms.size()),
      curvature_(program.numVars, 0.0),
      pending_(program.forms.size(), 0) {
  for (std::size_t k = 0; k < program.forms.size(); ++k) {
    formValue_[k] = activity(program.forms[k].terms, x_);
    value_ += contribution(k, formValue_[k]);
  }
  for (std::size_t j = 0; j < program.numVars; ++j)
    for (const Incidence& inc : program.varForms[j])
      curvature_[j] += program.forms[inc.form].weight * static_cast<double>(inc.coeff * inc.coeff);
}

double ObjectiveState::contribution(std::size_t form, long value) const {
  const Form& f = program_->forms[form];
  const double r = static_cast<double>(value) - f.target;
  return f.weight * r * r;
}

double ObjectiveState::gradient(std::uint32_t var) const {
  double g = 0;
  for (const Incidence& inc : program_->varForms[var]) {
    const Form& f = program_->forms[inc.form];
    g += 2.0 * f.weight * static_cast<double>(inc.coeff) *
         (static_cast<double>(formValue_[inc.form]) - f.target);
  }
  return g;
}

double ObjectiveState::singleVariableOptimum(std::uint32_t var) const {
  const double a = curvature_[var];
  const double xj = static_cast<double>(x_[var]);
  return a > 0 ? xj - gradient(var) / (2.0 * a) : xj;
}

void ObjectiveState::collect(const std::vector<Change>& changes) {
  touched_.clear();
  for (const Change& c : changes)
    for (const Incidence& inc : program_->varForms[c.var]) {
      if (pending_[inc.form] == 0) touched_.push_back(inc.form);
      pending_[inc.form] += inc.coeff * c.delta;
      // A pending sum that returns to 0 would be pushed twice; harmless (deduplicated below).
    }
}

double ObjectiveState::deltaFor(const std::vector<Change>& changes) {
  collect(changes);
  double delta = 0;
  for (const std::uint32_t k : touched_) {
    if (pending_[k] == 0) continue;
    delta += contribution(k, formValue_[k] + pending_[k]) - contribution(k, formValue_[k]);
    pending_[k] = 0;
  }
  return delta;
}

void ObjectiveState::apply(const std::vector<Change>& changes) {
  collect(changes);
  for (const std::uint32_t k : touched_) {
    formValue_[k] += pending_[k];
    pending_[k] = 0;
  }
  for (const Change& c : changes) x_[c.var] += c.delta;
  value_ = 0;
  for (std::size_t k = 0; k < formValue_.size(); ++k) value_ += contribution(k, formValue_[k]);
}

}  // namespace flexhex::solve::detail
