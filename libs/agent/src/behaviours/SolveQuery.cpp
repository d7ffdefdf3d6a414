// SolveQuery: the engine's constraint query (thesis §6.2) for the behaviour's variables, its
// values on a blackboard.
#include "KnowledgeBehaviourTypes.hpp"
#include "Parameters.hpp"

namespace knowteam::agent {

namespace {

std::vector<std::string> variablesOf(const engine::BehaviourContext& context) {
  const auto value = context.parameter("variables");
  std::vector<std::string> names;
  if (value.is_string()) {
    // "X, Y": names separated by commas or spaces.
    std::string name;
    for (const char c : value.get<std::string>() + ",") {
      if (c == ',' || c == ' ') {
        if (!name.empty()) {
          names.push_back(name);
        }
        name.clear();
      } else {
        name += c;
      }
    }
  } else if (value.is_array()) {
    for (const auto& v : value) {
      if (!v.is_string()) {
        throw parameterError(context, "variables", "must be a list of names");
      }
      names.push_back(v.get<std::string>());
    }
  } else {
    throw parameterError(context, "variables", "must be a name or a list of names");
  }
  if (names.empty()) {
    throw parameterError(context, "variables", "names no variable");
  }
  return names;
}

nlohmann::json valueJson(const engine::QueryResult& result, const std::string& name) {
  if (const auto n = result.number(name)) {
    return *n;
  }
  if (const auto s = result.symbol(name)) {
    return *s;
  }
  return nullptr;
}

}  // namespace

void SolveQuery::run(engine::BehaviourContext& context) {
  engine::Query query;
  query.solver = textParameter(context, "solver", {}, true);
  query.variables = variablesOf(context);
  const auto result = context.solve(query);
  if (!result.found) {
    context.fail(result.error.empty() ? "no solution" : result.error);
    return;
  }
  nlohmann::json values = nlohmann::json::object();
  for (const auto& name : query.variables) {
    values[name] = valueJson(result, name);
  }
  chosenBoard(context).set(textParameter(context, "output", "solution"), values);
  context.succeed();
}

}  // namespace knowteam::agent
