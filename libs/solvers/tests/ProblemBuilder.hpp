#pragma once

#include <deque>
#include <string>
#include <vector>

#include "knowteam/engine/constraints/Solver.hpp"

namespace knowteam::solvers::testing {

// Hand-built ConstraintProblems for the solvers' tests: what the engine composes, made directly.
// Conditions and quantifiers live here (stable addresses) as long as the problem.
class ProblemBuilder {
 public:
  explicit ProblemBuilder(engine::Solver& solver, AgentId self = AgentId(1)) : solver_(solver) {
    problem.self = self;
  }

  engine::SolverVariable* variable(const std::string& name) {
    engine::VariableDescription d;
    d.index = problem.variables.size();
    d.name = name;
    problem.variables.push_back(solver_.createVariable(d));
    return problem.variables.back().get();
  }

  // A quantifier over `agents` with these sorts: one variable "<sort>@<agent>" per agent and sort.
  const engine::model::Quantifier* quantifier(const std::vector<std::string>& sorts,
                                              const std::vector<AgentId>& agents) {
    auto& q = quantifiers_.emplace_back();
    q.name = "forall";
    q.quantifierType = "all";
    q.sorts = sorts;
    auto& quantified = quantified_.emplace_back();
    quantified.quantifier = &q;
    for (const AgentId agent : agents) {
      engine::ConstraintPart::AgentVariables av{agent, {}};
      for (const auto& sort : sorts) {
        engine::VariableDescription d;
        d.index = problem.variables.size();
        d.name = sort + "@" + agent.toString();
        d.quantifier = &q;
        d.sort = sort;
        d.agent = agent;
        problem.variables.push_back(solver_.createVariable(d));
        av.sorts.push_back(problem.variables.back().get());
      }
      quantified.agents.push_back(std::move(av));
    }
    return &q;
  }

  // A part with text in `plugin`; its names are the given free variables (by their names) and
  // its quantified the given quantifiers.
  engine::ConstraintPart& textPart(
      const std::string& plugin, const std::string& text,
      const std::vector<engine::SolverVariable*>& variables,
      const std::vector<const engine::model::Quantifier*>& quantifiers = {},
      const std::string& origin = "") {
    auto& c = conditions_.emplace_back();
    c.id = static_cast<engine::model::ElementId>(1000 + conditions_.size());
    c.name = "C" + std::to_string(conditions_.size());
    c.role = engine::model::ConditionRole::Runtime;
    c.pluginName = plugin;
    c.conditionString = text;
    auto& part = problem.parts.emplace_back();
    part.condition = &c;
    part.origin = origin.empty() ? "runtime condition '" + c.name + "' (" + std::to_string(c.id) +
                                       ") of Test (Test.pml)"
                                 : origin;
    part.planPath = "Test";
    for (auto* v : variables) {
      part.variables.push_back(v);
      part.names[v->description().name] = v;
    }
    for (const auto* q : quantifiers) {
      for (const auto& quantified : quantified_) {
        if (quantified.quantifier == q) {
          part.quantified.push_back(quantified);
        }
      }
    }
    return part;
  }

  engine::ConstraintPart& codePart(
      std::shared_ptr<const engine::Constraint> code,
      const std::vector<engine::SolverVariable*>& variables,
      const std::vector<const engine::model::Quantifier*>& quantifiers = {},
      const std::string& origin = "") {
    auto& part = textPart("DefaultPlugin", "", variables, quantifiers, origin);
    part.code = std::move(code);
    return part;
  }

  void teamValue(const engine::SolverVariable* v, AgentId agent, engine::SolverValue value) {
    problem.teamValues[v->description().index].push_back({agent, std::move(value)});
  }

  engine::ConstraintProblem problem;

 private:
  engine::Solver& solver_;
  std::deque<engine::model::Condition> conditions_;
  std::deque<engine::model::Quantifier> quantifiers_;
  std::deque<engine::ConstraintPart::Quantified> quantified_;
};

}  // namespace knowteam::solvers::testing
