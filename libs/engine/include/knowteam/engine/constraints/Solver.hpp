#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/core/Time.hpp"
#include "knowteam/engine/constraints/SolverValue.hpp"
#include "knowteam/engine/model/Condition.hpp"

namespace knowteam::engine {

// The general solver interface (thesis §6.2): the engine composes one problem from the constraints
// of the running plans (thesis §3.2.4) and hands it to a solver it knows only through this
// interface. Solvers are registered at runtime (Engine::registerSolver); the engine has no
// compile-time dependency on any.

// One variable of a composed problem. A free variable stands for every model variable bound to it
// along the running-plan path (thesis §3.2.3, Figure 3.11); an agent variable is one agent's copy
// of a quantifier's sort ("for all agents in scope", thesis §3.2.2).
struct VariableDescription {
  std::size_t index = 0;  // in ConstraintProblem::variables
  // The name solvers report it by: the representative's name (the topmost variable of its
  // binding class); for an agent variable "<sort>@<agent id>".
  std::string name;
  // Free variables: the representative and every model variable bound to it on the path.
  const model::Variable* variable = nullptr;
  std::vector<const model::Variable*> aliases;
  // Agent variables: the quantifier, its sort and the agent.
  const model::Quantifier* quantifier = nullptr;
  std::string sort;
  std::optional<AgentId> agent;
};

// Created by the solver for each variable of a problem (Solver::createVariable); a solver may
// derive from it to keep its own data.
class SolverVariable {
 public:
  explicit SolverVariable(VariableDescription description) : description_(std::move(description)) {}
  virtual ~SolverVariable() = default;
  const VariableDescription& description() const { return description_; }

 private:
  VariableDescription description_;
};

// A constraint written in C++ (the designer's Default plugin: code for one solver). Each solver
// defines its own subclass and recognises it with dynamic_cast; a part whose code belongs to
// another solver makes the query fail with a clear message.
class Constraint {
 public:
  virtual ~Constraint() = default;
};

// The contribution of one active condition (a precondition or runtime condition of a running plan,
// plantype or behaviour, or the precondition of a transition the agent passed).
struct ConstraintPart {
  const model::Condition* condition = nullptr;
  // "runtime condition 'HasHandle' (1002) of TransportHeavy (TransportHeavy.pml)", for messages.
  std::string origin;
  std::string planPath;  // the running plan whose store holds it, "CleanUp/TransportHeavy"
  // A C++ constraint registered for the condition, else null: then the constraint is the text in
  // condition->conditionString, in the formalism named by condition->pluginName.
  std::shared_ptr<const Constraint> code;
  // The condition's variables, in declaration order, and by the names its text uses.
  std::vector<SolverVariable*> variables;
  std::map<std::string, SolverVariable*, std::less<>> names;
  // Per quantifier of the condition: per agent in its scope (in id order), one variable per sort.
  struct AgentVariables {
    AgentId agent;
    std::vector<SolverVariable*> sorts;
  };
  struct Quantified {
    const model::Quantifier* quantifier = nullptr;
    std::vector<AgentVariables> agents;
  };
  std::vector<Quantified> quantified;
};

// What a teammate last shared for a variable (SolverResult), or this agent's previous solution.
struct KnownValue {
  AgentId agent;
  SolverValue value;
};

// One problem: every variable its parts use, the ones the behaviour asked for, and the parts,
// from the querying behaviour up to the top-level plan, none from a sibling branch (locality).
struct ConstraintProblem {
  AgentId self;
  TimePoint now{};
  std::vector<std::shared_ptr<SolverVariable>> variables;
  std::vector<SolverVariable*> queried;
  std::vector<ConstraintPart> parts;
  // By variable index: values teammates shared, and this agent's last solution (seeds, clusters).
  std::map<std::size_t, std::vector<KnownValue>> teamValues;
  std::map<std::size_t, SolverValue> previous;
};

struct Solution {
  bool found = false;
  std::vector<std::optional<SolverValue>> values;  // parallel to ConstraintProblem::variables
  std::optional<double> utility;
  std::string message;  // why nothing was found, when the solver can tell
};

// A solver, created once outside the engine and registered under a name. Called on behaviour
// threads, possibly several at once: implementations must be thread-safe. A constraint the
// solver cannot read (a syntax error, another formalism) is reported by throwing InputError that
// names the part's origin; the query then fails and nothing else changes.
class Solver {
 public:
  virtual ~Solver() = default;
  // Solvers create the variables of each problem; the default is the plain description.
  virtual std::shared_ptr<SolverVariable> createVariable(const VariableDescription& description) {
    return std::make_shared<SolverVariable>(description);
  }
  virtual bool existsSolution(const ConstraintProblem& problem) = 0;
  // A solution; optimises the problem's utility when it has one.
  virtual Solution getSolution(const ConstraintProblem& problem) = 0;
};

}  // namespace knowteam::engine
