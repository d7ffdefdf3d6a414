#pragma once

#include <string>

#include "knowteam/core/Error.hpp"
#include "knowteam/engine/runtime/Behaviour.hpp"

namespace knowteam::agent {

// Reading a generic behaviour's parameters: a missing or mistyped one is an InputError naming
// the behaviour and the parameter, which fails the behaviour with that message in the log.
std::string textParameter(const engine::BehaviourContext& context, const std::string& key,
                          const std::string& fallback = {}, bool required = false);
double secondsParameter(const engine::BehaviourContext& context, const std::string& key,
                        double fallback);
bool flagParameter(const engine::BehaviourContext& context, const std::string& key, bool fallback);
// The blackboard a behaviour reads or writes: the world's with `world: true`, else its own.
engine::Blackboard& chosenBoard(engine::BehaviourContext& context);
InputError parameterError(const engine::BehaviourContext& context, const std::string& key,
                          const std::string& message);

}  // namespace knowteam::agent
