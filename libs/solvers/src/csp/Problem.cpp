#include "knowteam/solvers/csp/Problem.hpp"

#include <cmath>

#include "knowteam/core/Error.hpp"

namespace knowteam::solvers::csp {

Term Problem::addVariable(std::string name, Domain domain) {
  if (!std::isfinite(domain.lower) || !std::isfinite(domain.upper) || domain.lower > domain.upper) {
    throw InputError("domain [" + std::to_string(domain.lower) + ", " +
                         std::to_string(domain.upper) + "] is empty or not finite",
                     Location::ofElement(name));
  }
  names_.push_back(std::move(name));
  domains_.push_back(domain);
  return Term::variable(names_.size() - 1);
}

void Problem::require(Formula formula) {
  required_.push_back(std::move(formula));
}

void Problem::maximise(Term utility) {
  utility_ = std::move(utility);
}

}  // namespace knowteam::solvers::csp
