#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/solvers/csp/Formula.hpp"
#include "knowteam/solvers/csp/Term.hpp"

namespace knowteam::solvers::csp {

struct Domain {
  double lower;
  double upper;
};

// A continuous non-linear CSP (ϕ, X, C) with an optional utility to maximise: variables with
// bounded real domains, a conjunction of required formulas, and a utility term.
class Problem {
 public:
  // Returns the variable's term. Throws knowteam::InputError for an empty or non-finite domain.
  Term addVariable(std::string name, Domain domain);
  void require(Formula formula);
  void maximise(Term utility);

  std::size_t variableCount() const { return names_.size(); }
  const std::string& name(std::size_t i) const { return names_.at(i); }
  const Domain& domain(std::size_t i) const { return domains_.at(i); }
  const std::vector<Domain>& domains() const { return domains_; }
  Formula constraint() const { return Formula::all(required_); }
  const std::vector<Formula>& required() const { return required_; }
  const std::optional<Term>& utility() const { return utility_; }

 private:
  std::vector<std::string> names_;
  std::vector<Domain> domains_;
  std::vector<Formula> required_;
  std::optional<Term> utility_;
};

}  // namespace knowteam::solvers::csp
