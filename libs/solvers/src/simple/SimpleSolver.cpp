#include "knowteam/solvers/simple/SimpleSolver.hpp"

#include <algorithm>
#include <optional>

#include "../text/PartVariables.hpp"
#include "../text/Statements.hpp"
#include "SimpleText.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::solvers::simple {

namespace {

using engine::SolverValue;
using Values = std::vector<SolverValue>;

bool contains(const Values& values, const SolverValue& v) {
  return std::any_of(values.begin(), values.end(), [&](const auto& x) { return sameValue(x, v); });
}

// Every variable's domain (the intersection over the parts), by index; nullopt: none given.
std::vector<std::optional<Values>> domainsOf(const engine::ConstraintProblem& problem) {
  std::vector<std::optional<Values>> domains(problem.variables.size());
  for (const auto& part : problem.parts) {
    if (part.code) {
      throw InputError("the simple solver reads only text of plugin 'Simple', not C++ constraints",
                       Location(part.origin));
    }
    if (text::trim(text::constraintText(part)).empty()) {
      continue;
    }
    if (!text::hasPlugin(part, "Simple")) {
      throw InputError("the constraint is written for plugin '" + part.condition->pluginName +
                           "', the simple solver reads plugin 'Simple'",
                       Location(part.origin));
    }
    for (const auto& statement : readSimpleText(part)) {
      for (const auto* variable : statement.variables) {
        auto& d = domains.at(variable->description().index);
        if (!d) {
          d = statement.values;
        } else {
          std::erase_if(*d, [&](const auto& v) { return !contains(statement.values, v); });
        }
      }
    }
  }
  return domains;
}

// Why there is no solution, or empty.
std::string checkDomains(const engine::ConstraintProblem& problem,
                         const std::vector<std::optional<Values>>& domains) {
  for (std::size_t i = 0; i < domains.size(); ++i) {
    const std::string& name = problem.variables[i]->description().name;
    if (!domains[i]) {
      return "simple: no part gives a domain for '" + name + "'";
    }
    if (domains[i]->empty()) {
      return "simple: the domains given for '" + name + "' have no common value";
    }
  }
  return {};
}

// What the team already has for a free variable: the value most teammates share (ties: the
// lowest agent id), else this agent's previous value; only values in the domain count.
std::optional<SolverValue> agreed(const engine::ConstraintProblem& problem, std::size_t index,
                                  const Values& domain) {
  if (const auto it = problem.teamValues.find(index); it != problem.teamValues.end()) {
    std::vector<engine::KnownValue> known = it->second;
    std::sort(known.begin(), known.end(),
              [](const auto& a, const auto& b) { return a.agent < b.agent; });
    std::optional<SolverValue> best;
    std::size_t bestCount = 0;
    for (const auto& k : known) {
      if (!contains(domain, k.value)) {
        continue;
      }
      const auto count = static_cast<std::size_t>(std::count_if(
          known.begin(), known.end(), [&](const auto& o) { return sameValue(o.value, k.value); }));
      if (count > bestCount) {
        best = k.value;
        bestCount = count;
      }
    }
    if (best) {
      return best;
    }
  }
  if (const auto it = problem.previous.find(index);
      it != problem.previous.end() && contains(domain, it->second)) {
    return it->second;
  }
  return std::nullopt;
}

// What an agent variable's own agent last had: this agent's previous value, or the value the
// teammate itself shared for its copy.
std::optional<SolverValue> ownersValue(const engine::ConstraintProblem& problem, std::size_t index,
                                       AgentId owner) {
  if (owner == problem.self) {
    if (const auto it = problem.previous.find(index); it != problem.previous.end()) {
      return it->second;
    }
    return std::nullopt;
  }
  if (const auto it = problem.teamValues.find(index); it != problem.teamValues.end()) {
    for (const auto& k : it->second) {
      if (k.agent == owner) {
        return k.value;
      }
    }
  }
  return std::nullopt;
}

// Per quantifier and sort, the variable indices of the agents' copies, in agent id order.
std::vector<std::vector<std::size_t>> agentGroups(const engine::ConstraintProblem& problem) {
  std::map<std::pair<const engine::model::Quantifier*, std::size_t>,
           std::vector<std::pair<AgentId, std::size_t>>>
      groups;
  for (const auto& part : problem.parts) {
    for (const auto& quantified : part.quantified) {
      for (const auto& agent : quantified.agents) {
        for (std::size_t s = 0; s < agent.sorts.size(); ++s) {
          if (agent.sorts[s] == nullptr) {
            continue;
          }
          auto& group = groups[{quantified.quantifier, s}];
          const std::pair member{agent.agent, agent.sorts[s]->description().index};
          if (std::find(group.begin(), group.end(), member) == group.end()) {
            group.push_back(member);
          }
        }
      }
    }
  }
  std::vector<std::vector<std::size_t>> out;
  for (auto& [key, members] : groups) {
    std::sort(members.begin(), members.end());
    auto& indices = out.emplace_back();
    for (const auto& m : members) {
      indices.push_back(m.second);
    }
  }
  return out;
}

}  // namespace

bool SimpleSolver::existsSolution(const engine::ConstraintProblem& problem) {
  return checkDomains(problem, domainsOf(problem)).empty();
}

engine::Solution SimpleSolver::getSolution(const engine::ConstraintProblem& problem) {
  const auto domains = domainsOf(problem);
  engine::Solution solution;
  solution.values.resize(problem.variables.size());
  solution.message = checkDomains(problem, domains);
  if (!solution.message.empty()) {
    return solution;
  }

  // Agents of one quantifier pick distinct values while their domains have enough.
  for (const auto& group : agentGroups(problem)) {
    Values taken;
    for (const std::size_t i : group) {
      if (solution.values[i]) {
        taken.push_back(*solution.values[i]);
        continue;
      }
      const Values& domain = *domains[i];
      const auto& description = problem.variables[i]->description();
      Values candidates;
      if (description.agent) {
        if (auto own = ownersValue(problem, i, *description.agent); own && contains(domain, *own)) {
          candidates.push_back(*own);
        }
      }
      candidates.insert(candidates.end(), domain.begin(), domain.end());
      const auto free = std::find_if(candidates.begin(), candidates.end(),
                                     [&](const auto& v) { return !contains(taken, v); });
      solution.values[i] = free != candidates.end() ? *free : candidates.front();
      taken.push_back(*solution.values[i]);
    }
  }
  for (std::size_t i = 0; i < domains.size(); ++i) {
    if (!solution.values[i]) {
      solution.values[i] = agreed(problem, i, *domains[i]).value_or(domains[i]->front());
    }
  }
  solution.found = true;
  return solution;
}

}  // namespace knowteam::solvers::simple
