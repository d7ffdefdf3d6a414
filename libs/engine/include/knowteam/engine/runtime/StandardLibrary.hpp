#pragma once

#include "knowteam/engine/runtime/ImplementationRegistry.hpp"

namespace knowteam::engine {

// The standard conditions of ALICA's standard library: AnyChildSuccess, AllChildSuccess,
// AnyChildFailure, AllChildFailure, AlwaysTrue (also AlwaysTrueCondition), AlwaysFalse, and
// two for the world blackboard: IsSet (parameter or input "key") and IsEqual ("key", "value").
void addStandardConditions(ImplementationRegistry& registry);

// Generic behaviours for tests and examples:
//   Succeed                    succeeds on its first run
//   Fail                       fails on its first run
//   Idle                       runs until stopped
//   RunFor {seconds, outcome}  runs for `seconds` of clock time, then succeeds (or fails when
//                              outcome is "fail")
//   WaitFor {key, value, timeout}  succeeds once the world or own blackboard has `key` (equal to
//                              `value` if given); fails after `timeout` seconds if given
//   SetValue {key, value}      writes `value` under `key` on the world blackboard and succeeds
void addGenericBehaviours(ImplementationRegistry& registry);

}  // namespace knowteam::engine
