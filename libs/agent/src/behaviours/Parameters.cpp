#include "Parameters.hpp"

#include <cmath>

namespace knowteam::agent {

InputError parameterError(const engine::BehaviourContext& context, const std::string& key,
                          const std::string& message) {
  const auto& b = context.behaviour();
  return InputError("parameter '" + key + "' " + message,
                    Location::ofElement(b.name + " (" + std::to_string(b.id) + ")"));
}

std::string textParameter(const engine::BehaviourContext& context, const std::string& key,
                          const std::string& fallback, bool required) {
  const auto value = context.parameter(key);
  if (value.is_null()) {
    if (required) {
      throw parameterError(context, key, "is missing");
    }
    return fallback;
  }
  if (value.is_string()) {
    return value.get<std::string>();
  }
  if (value.is_number() || value.is_boolean()) {
    return value.dump();
  }
  throw parameterError(context, key, "must be text, not " + value.dump());
}

double secondsParameter(const engine::BehaviourContext& context, const std::string& key,
                        double fallback) {
  auto value = context.parameter(key);
  if (value.is_null()) {
    return fallback;
  }
  if (value.is_string()) {
    try {
      value = std::stod(value.get<std::string>());
    } catch (const std::exception&) {
      throw parameterError(context, key, "must be a number of seconds, not " + value.dump());
    }
  }
  if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0) {
    throw parameterError(context, key, "must be a number of seconds, not " + value.dump());
  }
  return value.get<double>();
}

bool flagParameter(const engine::BehaviourContext& context, const std::string& key, bool fallback) {
  const auto value = context.parameter(key);
  if (value.is_null()) {
    return fallback;
  }
  if (value.is_boolean()) {
    return value.get<bool>();
  }
  if (value == "true" || value == "false") {
    return value == "true";
  }
  throw parameterError(context, key, "must be true or false, not " + value.dump());
}

engine::Blackboard& chosenBoard(engine::BehaviourContext& context) {
  return flagParameter(context, "world", false) ? context.world() : context.blackboard();
}

}  // namespace knowteam::agent
