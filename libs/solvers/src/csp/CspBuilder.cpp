#include "knowteam/solvers/csp/CspBuilder.hpp"

#include <algorithm>
#include <cmath>

#include "knowteam/core/Error.hpp"

namespace knowteam::solvers::csp {

namespace {

std::string show(Domain d) {
  return "[" + std::to_string(d.lower) + ", " + std::to_string(d.upper) + "]";
}

}  // namespace

CspBuilder::CspBuilder(const engine::ConstraintProblem& problem)
    : problem_(&problem), domains_(problem.variables.size()) {}

std::size_t CspBuilder::indexOf(const engine::SolverVariable* variable) const {
  if (variable != nullptr) {
    const std::size_t i = variable->description().index;
    if (i < problem_->variables.size() && problem_->variables[i].get() == variable) {
      return i;
    }
  }
  throw InputError(variable == nullptr ? "a null variable"
                                       : "variable '" + variable->description().name +
                                             "' is not one of this problem's variables",
                   Location(origin_));
}

Term CspBuilder::term(const engine::SolverVariable* variable) const {
  return Term::variable(indexOf(variable));
}

void CspBuilder::require(Formula formula) {
  required_.push_back(std::move(formula));
}

void CspBuilder::maximise(Term utility) {
  utilities_.push_back(std::move(utility));
}

void CspBuilder::domain(const engine::SolverVariable* variable, Domain domain) {
  const std::size_t i = indexOf(variable);
  if (!std::isfinite(domain.lower) || !std::isfinite(domain.upper) || domain.lower > domain.upper) {
    throw InputError("the domain " + show(domain) + " of '" + variable->description().name +
                         "' is empty or not finite",
                     Location(origin_));
  }
  auto& d = domains_[i];
  if (!d) {
    d = domain;
  } else {
    d->lower = std::max(d->lower, domain.lower);
    d->upper = std::min(d->upper, domain.upper);
  }
}

Domain CspBuilder::domainOf(std::size_t index, Domain defaultDomain) const {
  return domains_.at(index).value_or(defaultDomain);
}

Problem CspBuilder::build(Domain defaultDomain, std::string& emptyDomain) const {
  emptyDomain.clear();
  Problem problem;
  for (std::size_t i = 0; i < domains_.size(); ++i) {
    const Domain d = domainOf(i, defaultDomain);
    if (d.lower > d.upper) {
      emptyDomain = "the domains given for '" + problem_->variables[i]->description().name +
                    "' have no common value";
      return Problem{};
    }
    problem.addVariable(problem_->variables[i]->description().name, d);
  }
  for (const auto& f : required_) {
    problem.require(f);
  }
  if (!utilities_.empty()) {
    Term sum = utilities_.front();
    for (std::size_t i = 1; i < utilities_.size(); ++i) {
      sum = sum + utilities_[i];
    }
    problem.maximise(sum);
  }
  return problem;
}

}  // namespace knowteam::solvers::csp
