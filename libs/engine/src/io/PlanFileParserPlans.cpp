// PlanFileParser: plans and their parts (entry points, states, plan uses, transitions,
// synchronisations).
#include "PlanFileParser.hpp"
#include "PlanFileParserSupport.hpp"

namespace knowteam::engine::io::detail {

using model::ElementKind;
using nlohmann::json;

void PlanFileParser::parsePlan(const json& j, const std::string& path) {
  JsonFields f(j, path, context_,
               {"id", "name", "comment", "relativeDirectory", "variables", "masterPlan",
                "utilityThreshold", "preCondition", "runtimeCondition", "entryPoints", "states",
                "transitions", "synchronisations", "blackboard", "frequency", "implementationName",
                "inheritBlackboard", "isInterface", "libraryName"});
  if (!f.valid()) {
    return;
  }
  auto owned = std::make_unique<model::Plan>();
  auto& plan = builder_.add(std::move(owned));
  parseAbstractPlanCommon(f, plan);
  plan.masterPlan = f.boolean("masterPlan", false);
  plan.isInterface = f.boolean("isInterface", false);
  plan.utilityThreshold = f.number("utilityThreshold", 0.0);
  plan.frequency = static_cast<int>(f.integer("frequency", 0));
  plan.preCondition = parseInlineCondition(f.value("preCondition"), f.at("preCondition"),
                                           model::ConditionRole::Pre);
  plan.runtimeCondition = parseInlineCondition(
      f.value("runtimeCondition"), f.at("runtimeCondition"), model::ConditionRole::Runtime);
  const auto* eps = f.array("entryPoints");
  const auto* states = f.array("states");
  const auto* transitions = f.array("transitions");
  const auto* syncs = f.array("synchronisations");
  // Reserved up front: elements are referenced by address once parsed.
  plan.entryPoints.reserve(eps ? eps->size() : 0);
  plan.states.reserve(states ? states->size() : 0);
  plan.transitions.reserve(transitions ? transitions->size() : 0);
  plan.synchronisations.reserve(syncs ? syncs->size() : 0);
  for (std::size_t i = 0; eps && i < eps->size(); ++i) {
    parseEntryPoint((*eps)[i], item(path, "entryPoints", i), plan);
  }
  for (std::size_t i = 0; states && i < states->size(); ++i) {
    parseState((*states)[i], item(path, "states", i), plan);
  }
  for (std::size_t i = 0; transitions && i < transitions->size(); ++i) {
    parseTransition((*transitions)[i], item(path, "transitions", i), plan);
  }
  for (std::size_t i = 0; syncs && i < syncs->size(); ++i) {
    parseSynchronisation((*syncs)[i], item(path, "synchronisations", i), plan);
  }
  index(plan, ElementKind::Plan, path);
  for (std::size_t i = 0; i < plan.variables.size(); ++i) {
    index(plan.variables[i], ElementKind::Variable, item(path, "variables", i));
  }
}

void PlanFileParser::parseEntryPoint(const json& j, const std::string& path, model::Plan& plan) {
  JsonFields f(j, path, context_,
               {"id", "name", "comment", "successRequired", "minCardinality", "maxCardinality",
                "task", "state", "plan", "isDynamic", "positionWeb"});
  if (!f.valid()) {
    return;
  }
  auto& ep = plan.entryPoints.emplace_back();
  ep.id = f.id().value_or(0);
  ep.name = f.string("name");
  ep.comment = f.string("comment");
  ep.file = context_.file;
  ep.plan = &plan;
  ep.successRequired = f.boolean("successRequired", false);
  ep.dynamic = f.boolean("isDynamic", false);
  ep.minCardinality = static_cast<int>(f.integer("minCardinality", 0));
  ep.maxCardinality = static_cast<int>(f.integer("maxCardinality", 2147483647));
  if (const auto* v = f.value("plan"); v != nullptr && toElementId(*v) != plan.id) {
    f.error("plan", "entry point names plan " + v->dump() + " but is inside plan " +
                        std::to_string(plan.id));
  }
  auto* target = &ep;
  if (const auto* task = f.value("task")) {
    reference(
        f.at("task"), ep.id, *task, {ElementKind::Task},
        [target](const model::Element* e, ElementKind) { target->task = as<model::Task>(e); });
  }  // a missing task is reported by the validator
  if (const auto* state = f.value("state")) {
    reference(
        f.at("state"), ep.id, *state, {ElementKind::State},
        [target](const model::Element* e, ElementKind) { target->state = as<model::State>(e); });
  }
  index(ep, ElementKind::EntryPoint, path);
}

void PlanFileParser::parseUse(const json& j, const std::string& path, model::AbstractPlanUse& use) {
  JsonFields f(j, path, context_,
               {"id", "name", "comment", "abstractPlan", "configuration", "keyMapping"});
  if (!f.valid()) {
    return;
  }
  use.id = f.id().value_or(0);
  use.name = f.string("name");
  use.comment = f.string("comment");
  use.file = context_.file;
  auto* target = &use;
  if (const auto* ap = f.value("abstractPlan")) {
    reference(f.at("abstractPlan"), use.id, *ap, abstractPlanKinds(),
              [target](const model::Element* e, ElementKind k) {
                target->abstractPlan = asAbstractPlan(e, k);
              });
  } else {
    f.error("abstractPlan", "state entry without abstractPlan");
  }
  if (const auto* cfg = f.value("configuration")) {
    if (cfg->is_object()) {
      JsonFields c(*cfg, f.at("configuration"), context_,
                   {"id", "name", "comment", "parameters", "keyValuePairs", "relativeDirectory"});
      use.configurationName = c.string("name");
      const auto* params = c.object("parameters");
      if (params == nullptr) {
        params = c.object("keyValuePairs");
      }
      if (params != nullptr) {
        for (const auto& [k, v] : params->items()) {
          use.parameters[k] = v;
        }
      }
    } else {
      reference(f.at("configuration"), use.id, *cfg, {ElementKind::Configuration},
                [target](const model::Element* e, ElementKind) {
                  const auto* c = static_cast<const Configuration*>(e);
                  target->configurationName = c->name;
                  for (const auto& [k, v] : c->parameters) {
                    target->parameters[k] = v;
                  }
                });
    }
  }
  parseKeyMapping(f.object("keyMapping"), f.at("keyMapping"), use.keyMapping);
  for (const auto& input : use.keyMapping.inputs) {
    if (!input.parentKey) {
      use.parameters[input.childKey] = input.value;
    }
  }
  index(use, ElementKind::AbstractPlanUse, path);
}

void PlanFileParser::parseState(const json& j, const std::string& path, model::Plan& plan) {
  JsonFields f(j, path, context_,
               {"type", "id", "name", "comment", "entryPoint", "parentPlan",
                "confAbstractPlanWrappers", "variableBindings", "outTransitions", "inTransitions",
                "positionWeb", "postCondition", "success"});
  if (!f.valid()) {
    return;
  }
  auto& s = plan.states.emplace_back();
  s.id = f.id().value_or(0);
  s.name = f.string("name");
  s.comment = f.string("comment");
  s.file = context_.file;
  s.plan = &plan;
  const std::string type = f.string("type", "State");
  if (type == "State") {
    s.kind = model::StateKind::Normal;
  } else if (type == "TerminalState") {
    if (f.value("success") == nullptr) {
      f.error("success", "terminal state without 'success' (true: success, false: failure)");
    }
    s.kind = f.boolean("success", true) ? model::StateKind::Success : model::StateKind::Failure;
  } else if (type == "SuccessState") {
    s.kind = model::StateKind::Success;
  } else if (type == "FailureState") {
    s.kind = model::StateKind::Failure;
  } else {
    f.error("type", "unknown state type '" + type + "'");
  }
  if (const auto* v = f.value("parentPlan"); v != nullptr && toElementId(*v) != plan.id) {
    f.error("parentPlan", "state names parent plan " + v->dump() + " but is inside plan " +
                              std::to_string(plan.id));
  }
  s.postCondition = parseInlineCondition(f.value("postCondition"), f.at("postCondition"),
                                         model::ConditionRole::Post);
  auto* target = &s;
  if (const auto* ep = f.value("entryPoint")) {
    reference(f.at("entryPoint"), s.id, *ep, {ElementKind::EntryPoint},
              [target](const model::Element* e, ElementKind) {
                target->entryPoint = as<model::EntryPoint>(e);
              });
  }
  if (const auto* uses = f.array("confAbstractPlanWrappers")) {
    s.uses.resize(uses->size());
    for (std::size_t i = 0; i < uses->size(); ++i) {
      parseUse((*uses)[i], item(path, "confAbstractPlanWrappers", i), s.uses[i]);
    }
  }
  parseBindings(f.array("variableBindings"), f.at("variableBindings"), s.bindings);
  references(f, "outTransitions", {ElementKind::Transition},
             [target](const model::Element* e, ElementKind) {
               target->outTransitions.push_back(as<model::Transition>(e));
             });
  references(f, "inTransitions", {ElementKind::Transition},
             [target](const model::Element* e, ElementKind) {
               target->inTransitions.push_back(as<model::Transition>(e));
             });
  index(s, ElementKind::State, path);
}

void PlanFileParser::parseTransition(const json& j, const std::string& path, model::Plan& plan) {
  JsonFields f(j, path, context_,
               {"id", "name", "comment", "inState", "outState", "preCondition", "condition",
                "synchronisation", "keyMapping", "pointsWeb"});
  if (!f.valid()) {
    return;
  }
  auto& t = plan.transitions.emplace_back();
  t.id = f.id().value_or(0);
  t.name = f.string("name");
  t.comment = f.string("comment");
  t.file = context_.file;
  auto* target = &t;
  const auto state = [&](std::string_view key, const model::State** slot) {
    if (const auto* v = f.value(key)) {
      reference(f.at(key), t.id, *v, {ElementKind::State},
                [slot](const model::Element* e, ElementKind) { *slot = as<model::State>(e); });
    } else {
      f.error(key, "transition without " + std::string(key));
    }
  };
  state("inState", &t.from);
  state("outState", &t.to);
  t.preCondition = parseInlineCondition(f.value("preCondition"), f.at("preCondition"),
                                        model::ConditionRole::Transition);
  t.condition = t.preCondition;
  if (const auto* c = f.value("condition")) {
    reference(f.at("condition"), t.id, *c, {ElementKind::Condition},
              [target](const model::Element* e, ElementKind) {
                target->condition = as<model::Condition>(e);
              });
  }
  if (const auto* sync = f.value("synchronisation")) {
    reference(f.at("synchronisation"), t.id, *sync, {ElementKind::Synchronisation},
              [target](const model::Element* e, ElementKind) {
                target->synchronisation = as<model::Synchronisation>(e);
              });
  }
  parseKeyMapping(f.object("keyMapping"), f.at("keyMapping"), t.keyMapping);
  index(t, ElementKind::Transition, path);
  (void)plan;
}

void PlanFileParser::parseSynchronisation(const json& j, const std::string& path,
                                          model::Plan& plan) {
  JsonFields f(j, path, context_,
               {"id", "name", "comment", "plan", "syncedTransitions", "talkTimeout", "syncTimeout",
                "failOnSyncTimeout", "positionWeb"});
  if (!f.valid()) {
    return;
  }
  auto& s = plan.synchronisations.emplace_back();
  s.id = f.id().value_or(0);
  s.name = f.string("name");
  s.comment = f.string("comment");
  s.file = context_.file;
  s.plan = &plan;
  s.talkTimeout = std::chrono::milliseconds(f.integer("talkTimeout", 30));
  s.syncTimeout = std::chrono::milliseconds(f.integer("syncTimeout", 10000));
  s.failOnSyncTimeout = f.boolean("failOnSyncTimeout", false);
  if (s.talkTimeout.count() < 0 || s.syncTimeout.count() < 0) {
    f.error("", "negative synchronisation timeout");
  }
  if (const auto* v = f.value("plan"); v != nullptr && toElementId(*v) != plan.id) {
    f.error("plan", "synchronisation names plan " + v->dump() + " but is inside plan " +
                        std::to_string(plan.id));
  }
  auto* target = &s;
  references(f, "syncedTransitions", {ElementKind::Transition},
             [target](const model::Element* e, ElementKind) {
               target->transitions.push_back(as<model::Transition>(e));
             });
  index(s, ElementKind::Synchronisation, path);
}

}  // namespace knowteam::engine::io::detail
