#include "AspQueryProgram.hpp"

#include <algorithm>
#include <set>

#include "AspSyntax.hpp"
#include "AspVariables.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/solvers/asp/AspConstraint.hpp"

namespace knowteam::solvers::asp {

namespace {

using engine::ConstraintPart;
using engine::ConstraintProblem;
using engine::SolverVariable;

constexpr std::size_t kMaxCopies = 4096;  // agent combinations one part may expand to

InputError partError(const ConstraintPart& part, const std::string& what) {
  return InputError("ASP constraint of " + part.origin + ": " + what,
                    Location::ofElement(part.origin));
}

// The part's text: its AspConstraint's, else its condition string (pluginName "ASP").
AspText partText(const ConstraintPart& part) {
  if (part.code) {
    const auto* asp = dynamic_cast<const AspConstraint*>(part.code.get());
    if (asp == nullptr) {
      throw partError(part,
                      "its C++ constraint belongs to another solver (the ASP solver reads "
                      "only AspConstraint)");
    }
    return asp->text(part);
  }
  if (part.condition == nullptr) {
    throw partError(part, "it has neither a condition nor a C++ constraint");
  }
  if (part.condition->pluginName != "ASP") {
    throw partError(part,
                    "it is written for the plugin '" + part.condition->pluginName + "', not 'ASP'");
  }
  auto text = AspText::parse(part.condition->conditionString);
  if (text.body.empty()) {
    throw partError(part, "its condition string has no rule body");
  }
  return text;
}

// Parses the text on its own so that a syntax error names this part, not the joined query.
void checkSyntax(const ConstraintPart& part, const AspText& text) {
  const auto fail = [&](const std::string& what) { return partError(part, what); };
  checkRuleBody(text.body, part.origin, fail);
  for (const auto& statement : text.optimisation) {
    checkOptimisation(statement, part.origin, fail);
  }
}

std::size_t indexOf(const ConstraintPart& part, const ConstraintProblem& problem,
                    const SolverVariable* variable, std::string_view name) {
  if (variable == nullptr || variable->description().index >= problem.variables.size()) {
    throw partError(part, "variable '" + std::string(name) + "' is not in the problem");
  }
  return variable->description().index;
}

// One copy of a part's text per combination of agents of the quantifiers whose sorts it uses.
struct Copy {
  std::map<std::string, const SolverVariable*, std::less<>> sorts;
};

std::vector<Copy> copiesOf(const ConstraintPart& part, const std::vector<std::string>& used) {
  std::vector<Copy> copies(1);
  for (const auto& q : part.quantified) {
    if (q.quantifier == nullptr) {
      continue;
    }
    const auto& sorts = q.quantifier->sorts;
    for (const auto& sort : sorts) {
      if (!isAspVariable(sort)) {
        throw partError(part, "quantifier sort '" + sort +
                                  "' is no ASP variable (it must start with an upper-case "
                                  "letter)");
      }
    }
    // A sort the text uses stands for every agent's copy; the engine also names the agent's own
    // copy by it (ConstraintPart::names), a free variable of that name shadows it.
    const bool usesIt = std::any_of(sorts.begin(), sorts.end(), [&](const std::string& s) {
      const auto named = part.names.find(s);
      const bool free = named != part.names.end() && named->second != nullptr &&
                        named->second->description().quantifier != q.quantifier;
      return !free && std::find(used.begin(), used.end(), s) != used.end();
    });
    if (!usesIt) {
      continue;
    }
    if (copies.size() * q.agents.size() > kMaxCopies) {
      throw partError(
          part, "its quantifiers expand to more than " + std::to_string(kMaxCopies) + " copies");
    }
    std::vector<Copy> next;
    for (const auto& copy : copies) {
      for (const auto& agent : q.agents) {
        Copy c = copy;
        for (std::size_t s = 0; s < sorts.size() && s < agent.sorts.size(); ++s) {
          c.sorts[sorts[s]] = agent.sorts[s];
        }
        next.push_back(std::move(c));
      }
    }
    copies = std::move(next);
  }
  return copies;
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\n");
  if (first == std::string::npos) {
    return {};
  }
  return s.substr(first, s.find_last_not_of(" \t\n") - first + 1);
}

// Appends `chosen` to the condition of every element of `#minimize { .. }.` / `#maximize`.
std::string overChosen(const ConstraintPart& part, const std::string& statement,
                       const std::string& chosen) {
  const auto open = statement.find('{');
  const auto close = statement.rfind('}');
  if (open == std::string::npos || close == std::string::npos || close < open) {
    throw partError(part, "optimisation statement '" + statement + "' has no { elements }");
  }
  std::string out = statement.substr(0, open + 1);
  bool first = true;
  for (auto element :
       splitOutside(std::string_view(statement).substr(open + 1, close - open - 1), ';')) {
    if (element.find_first_not_of(" \t\n") == std::string::npos) {
      continue;
    }
    const auto pieces = splitOutside(element, ':');
    const std::string terms = trimmed(pieces.front());
    std::string condition;
    for (std::size_t i = 1; i < pieces.size(); ++i) {
      condition += (i > 1 ? ":" : "") + pieces[i];
    }
    condition = trimmed(condition);
    const bool hasCondition = !condition.empty();
    out += (first ? " " : "; ") + terms + " : " + (hasCondition ? condition + ", " : "") + chosen;
    first = false;
  }
  out += " }" + statement.substr(close + 1);
  if (!out.ends_with('.')) {
    out += '.';
  }
  return out;
}

std::string tupleAtom(const char* name, const std::vector<std::string>& arguments) {
  if (arguments.empty()) {
    return name;
  }
  std::string out = std::string(name) + "(";
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    out += (i > 0 ? "," : "") + arguments[i];
  }
  return out + ")";
}

}  // namespace

AspQueryProgram composeQuery(const ConstraintProblem& problem) {
  AspQueryProgram out;
  std::vector<std::string> bodies;
  std::vector<std::string> optimisation;  // renamed, not yet over the chosen tuple
  std::set<std::size_t> used;
  std::set<std::size_t> inOptimisation;
  std::vector<const ConstraintPart*> optimisationParts;

  for (std::size_t p = 0; p < problem.parts.size(); ++p) {
    const auto& part = problem.parts[p];
    out.origins += (p > 0 ? "; " : "") + part.origin;
    const AspText text = partText(part);
    for (const auto& [name, variable] : part.names) {
      if (!isAspVariable(name)) {
        throw partError(part, "variable '" + name +
                                  "' is no ASP variable (it must start with an upper-case "
                                  "letter)");
      }
      indexOf(part, problem, variable, name);
    }
    checkSyntax(part, text);

    std::string all = text.body;
    for (const auto& statement : text.optimisation) {
      all += "\n" + statement;
    }
    const auto copies = copiesOf(part, variablesOf(all));
    for (std::size_t c = 0; c < copies.size(); ++c) {
      const auto& copy = copies[c];
      std::set<std::size_t>* into = &used;
      const auto rename = [&](std::string_view token) -> std::string {
        if (token.starts_with("KT_") && token.size() > 3 &&
            token.find_first_not_of("0123456789", 3) == std::string_view::npos) {
          const auto index = std::stoull(std::string(token.substr(3)));
          if (index >= problem.variables.size()) {
            throw partError(part, "'" + std::string(token) + "' names no variable of the problem");
          }
          into->insert(index);
          return std::string(token);
        }
        const SolverVariable* variable = nullptr;
        if (const auto s = copy.sorts.find(token); s != copy.sorts.end()) {
          variable = s->second;
        } else if (const auto it = part.names.find(token); it != part.names.end()) {
          variable = it->second;
        }
        if (variable != nullptr) {
          const auto index = indexOf(part, problem, variable, token);
          into->insert(index);
          return "KT_" + std::to_string(index);
        }
        // A variable local to this part's copy: kept apart from every other part's.
        return "KT_L" + std::to_string(p) + "_" + std::to_string(c) + "_" + std::string(token);
      };
      bodies.push_back(renameVariables(text.body, rename));
      into = &inOptimisation;
      for (const auto& statement : text.optimisation) {
        optimisation.push_back(renameVariables(statement, rename));
        optimisationParts.push_back(&part);
      }
    }
  }

  out.tuple.assign(used.begin(), used.end());
  for (const auto index : inOptimisation) {
    if (!used.contains(index)) {
      throw InputError("ASP constraints of " + out.origins + ": variable '" +
                           problem.variables[index]->description().name +
                           "' appears in an optimisation statement but in no rule body",
                       Location::ofElement(out.origins));
    }
  }
  std::vector<std::string> arguments;
  std::vector<std::string> anonymous;
  for (const auto index : out.tuple) {
    arguments.push_back("KT_" + std::to_string(index));
    anonymous.emplace_back("_");
  }
  const auto solution = tupleAtom(kSolutionAtom, arguments);
  const auto chosen = tupleAtom(kChosenAtom, arguments);
  out.rules = solution;
  if (!bodies.empty()) {
    out.rules += " :-";
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      out.rules += (i > 0 ? ",\n  " : "\n  ") + bodies[i];
    }
  }
  out.rules += ".\n";
  out.rules +=
      "1 { " + chosen + " : " + solution + " } 1 :- " + tupleAtom(kSolutionAtom, anonymous) + ".\n";
  for (std::size_t i = 0; i < optimisation.size(); ++i) {
    out.rules += overChosen(*optimisationParts[i], optimisation[i], chosen) + "\n";
  }
  out.optimises = !optimisation.empty();
  return out;
}

}  // namespace knowteam::solvers::asp
