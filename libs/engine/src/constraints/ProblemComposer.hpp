#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "SolverResults.hpp"
#include "knowteam/engine/constraints/Query.hpp"
#include "knowteam/engine/constraints/Solver.hpp"
#include "knowteam/engine/runtime/RunningPlan.hpp"

namespace knowteam::engine {

using ConstraintCode = std::map<const model::Condition*, std::shared_ptr<const Constraint>>;
using AgentsInScope =
    std::function<std::vector<AgentId>(const RunningPlan& node, const model::Quantifier&)>;

struct CompositionInputs {
  const RunningPlan& behaviour;  // the querying behaviour's node
  const Query& query;
  Solver& solver;  // creates the variables
  AgentId self;
  TimePoint now;
  const ConstraintCode& code;  // C++ constraints by condition
  AgentsInScope agentsInScope;
  const SolverResults& results;
};

// A problem ready for the solver, with how the behaviour's names map onto its variables.
struct ComposedProblem {
  ConstraintProblem problem;
  // The query's names, in order: the variable, and for a quantifier's sort every agent's copy.
  std::vector<SolverVariable*> named;
  std::vector<std::vector<SolverVariable*>> copies;
  // Where each variable's value is kept and shared (SolverResults key); own ones only.
  std::map<std::size_t, SolverResults::Key> ownKeys;
};

// The CSP construction of thesis §3.2.4: from the querying behaviour up to the top-level plan,
// the active conditions of every plan, plantype and behaviour on that path (preconditions and
// runtime conditions; transition preconditions the agent passed), whose variables are joined by
// the bindings of states and plantypes on the path (transitively, Figures 3.10 and 3.11), and
// quantified variables copied per agent in their scope. Only the parts connected to the queried
// variables are kept; nothing from a sibling branch can enter (locality). An error message when
// a queried name is unknown.
std::variant<ComposedProblem, std::string> composeProblem(const CompositionInputs& in);

// True when the condition carries a constraint: a registered C++ one, or text of a plugin other
// than the designer's Default plugin.
bool hasConstraint(const model::Condition& condition, const ConstraintCode& code);

}  // namespace knowteam::engine
