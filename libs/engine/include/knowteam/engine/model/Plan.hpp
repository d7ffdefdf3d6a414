#pragma once

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "knowteam/engine/model/AbstractPlan.hpp"
#include "knowteam/engine/model/Task.hpp"

namespace knowteam::engine::model {

struct Plan;
struct State;
struct Transition;
struct Synchronisation;

// The initial state of one state machine of a plan, with its task and cardinalities (§3.1.1).
struct EntryPoint : Element {
  const Task* task = nullptr;
  int minCardinality = 0;
  int maxCardinality = 0;
  bool successRequired = false;
  bool dynamic = false;
  const State* state = nullptr;
  const Plan* plan = nullptr;
};

// One occurrence of a behaviour, plan, plantype or placeholder in a state, with its behaviour
// configuration (key-value parameters, thesis §3.2.1) and 2023 blackboard key mapping.
struct AbstractPlanUse : Element {
  const AbstractPlan* abstractPlan = nullptr;
  std::map<std::string, nlohmann::json> parameters;
  std::string configurationName;  // 2020: the configuration's name, if any
  KeyMapping keyMapping;
};

enum class StateKind { Normal, Success, Failure };
const char* toString(StateKind kind);

struct State : Element {
  StateKind kind = StateKind::Normal;
  const Plan* plan = nullptr;
  const EntryPoint* entryPoint = nullptr;  // set on initial states
  std::vector<AbstractPlanUse> uses;
  std::vector<VariableBinding> bindings;
  std::vector<const Transition*> outTransitions;
  std::vector<const Transition*> inTransitions;
  const Condition* postCondition = nullptr;  // terminal states

  bool terminal() const { return kind != StateKind::Normal; }
};

struct Transition : Element {
  const State* from = nullptr;
  const State* to = nullptr;
  // What the engine evaluates: the repository condition (2023) if named, else the inline one.
  const Condition* condition = nullptr;
  // The inline precondition as written (2020: the condition; 2023: carries variables and
  // quantifiers for constraints beside the repository condition). May be null.
  const Condition* preCondition = nullptr;
  KeyMapping keyMapping;
  const Synchronisation* synchronisation = nullptr;
};

// Transitions that a group of agents passes together (thesis §3.1.6).
struct Synchronisation : Element {
  const Plan* plan = nullptr;
  std::vector<const Transition*> transitions;
  std::chrono::milliseconds talkTimeout{30};
  std::chrono::milliseconds syncTimeout{10000};
  bool failOnSyncTimeout = false;
};

// A set of state machines working towards a common goal (thesis §3.1.3).
struct Plan : AbstractPlan {
  Plan() : AbstractPlan(AbstractPlanKind::Plan) {}
  bool masterPlan = false;
  bool isInterface = false;
  double utilityThreshold = 0.0;
  int frequency = 0;
  std::vector<EntryPoint> entryPoints;
  std::vector<State> states;
  std::vector<Transition> transitions;
  std::vector<Synchronisation> synchronisations;

  const State* findState(ElementId stateId) const;
  const EntryPoint* findEntryPoint(ElementId entryPointId) const;
};

// Alternative plans, of which one is chosen by utility (thesis §3.1.3).
struct AnnotatedPlan : Element {
  const Plan* plan = nullptr;
  bool activated = true;
};

struct PlanType : AbstractPlan {
  PlanType() : AbstractPlan(AbstractPlanKind::PlanType) {}
  std::vector<AnnotatedPlan> plans;
  std::vector<VariableBinding> bindings;
};

}  // namespace knowteam::engine::model
