#pragma once

// Hand-built constraint problems for the ASP solver's tests: the structs are plain, variables come
// from the solver (Solver::createVariable), conditions and variables live as long as the builder.
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "knowteam/engine/constraints/Solver.hpp"

namespace knowteam::solvers::asp::testing {

namespace model = engine::model;

class ProblemBuilder {
 public:
  explicit ProblemBuilder(engine::Solver& solver, AgentId self = AgentId(1)) : solver_(solver) {
    problem_.self = self;
  }

  // A free variable of the problem.
  engine::SolverVariable* variable(const std::string& name) {
    auto& v = variables_.emplace_back();
    v.name = name;
    v.id = 1000 + variables_.size();
    engine::VariableDescription d;
    d.index = problem_.variables.size();
    d.name = name;
    d.variable = &v;
    return add(d);
  }

  // One agent's copy of a quantifier's sort.
  engine::SolverVariable* agentVariable(const model::Quantifier& quantifier,
                                        const std::string& sort, AgentId agent) {
    engine::VariableDescription d;
    d.index = problem_.variables.size();
    d.name = sort + "@" + agent.toString();
    d.quantifier = &quantifier;
    d.sort = sort;
    d.agent = agent;
    return add(d);
  }

  model::Quantifier& quantifier(std::vector<std::string> sorts) {
    auto& q = quantifiers_.emplace_back();
    q.quantifierType = "all";
    q.sorts = std::move(sorts);
    return q;
  }

  // A part from a condition string in `plugin`'s formalism, its text names bound to variables.
  // The reference is valid until the next part is added.
  engine::ConstraintPart& text(const std::string& origin, const std::string& conditionString,
                               std::map<std::string, engine::SolverVariable*> names = {},
                               const std::string& plugin = "ASP") {
    auto& c = conditions_.emplace_back();
    c.name = origin;
    c.role = model::ConditionRole::Runtime;
    c.conditionString = conditionString;
    c.pluginName = plugin;
    auto& part = problem_.parts.emplace_back();
    part.condition = &c;
    part.origin = origin;
    for (auto& [name, variable] : names) {
      part.variables.push_back(variable);
      part.names.emplace(name, variable);
    }
    return part;
  }

  // A part whose constraint is C++ code.
  engine::ConstraintPart& code(const std::string& origin,
                               std::shared_ptr<const engine::Constraint> constraint,
                               std::map<std::string, engine::SolverVariable*> names = {}) {
    auto& part = text(origin, "", std::move(names), "Default");
    part.code = std::move(constraint);
    return part;
  }

  void query(engine::SolverVariable* variable) { problem_.queried.push_back(variable); }
  const engine::ConstraintProblem& problem() const { return problem_; }

 private:
  engine::SolverVariable* add(const engine::VariableDescription& d) {
    problem_.variables.push_back(solver_.createVariable(d));
    return problem_.variables.back().get();
  }

  engine::Solver& solver_;
  engine::ConstraintProblem problem_;
  std::deque<model::Variable> variables_;
  std::deque<model::Quantifier> quantifiers_;
  std::deque<model::Condition> conditions_;
};

}  // namespace knowteam::solvers::asp::testing
