#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/engine/constraints/SolverValue.hpp"

namespace knowteam::engine {

// What a behaviour asks (BehaviourContext::solve): values for some variables by name, from the
// solver registered under `solver`. A name is a variable of the behaviour, else of a plan or
// plantype above it, else a quantifier's sort (the agent's own copy is returned, every agent's in
// agentValues).
struct Query {
  std::string solver;
  std::vector<std::string> variables;
};

struct QueryResult {
  bool found = false;
  // Set when no problem could be composed or solved: an unknown solver or variable, a constraint
  // the solver cannot read, a behaviour being stopped. found is false then.
  std::string error;
  std::map<std::string, SolverValue> values;
  std::map<std::string, std::map<AgentId, SolverValue>> agentValues;
  std::optional<double> utility;
  std::size_t constraintParts = 0;  // how many active conditions contributed

  // The value of a variable as a number / a symbol, when found.
  std::optional<double> number(const std::string& name) const;
  std::optional<std::string> symbol(const std::string& name) const;
};

}  // namespace knowteam::engine
