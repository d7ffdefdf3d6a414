#include "knowteam/engine/io/CanonicalWriter.hpp"

#include <algorithm>
#include <fstream>

#include "knowteam/core/Error.hpp"

namespace knowteam::engine::io {

using nlohmann::json;

namespace {

template <typename T>
std::vector<const T*> sortedById(const std::vector<std::unique_ptr<T>>& items) {
  std::vector<const T*> out;
  for (const auto& i : items) {
    out.push_back(i.get());
  }
  std::sort(out.begin(), out.end(), [](const T* a, const T* b) { return a->id < b->id; });
  return out;
}

json ref(const model::Element* e) {
  return e == nullptr ? json(nullptr) : json(e->id);
}

json element(const model::Element& e) {
  return {{"id", e.id}, {"name", e.name}, {"comment", e.comment}};
}

json variables(const std::vector<model::Variable>& vars) {
  json out = json::array();
  for (const auto& v : vars) {
    auto j = element(v);
    j["variableType"] = v.type;
    out.push_back(j);
  }
  return out;
}

json blackboard(const std::vector<model::BlackboardEntry>& entries) {
  json out = json::array();
  for (const auto& e : entries) {
    out.push_back({{"id", e.id},
                   {"key", e.key},
                   {"type", e.type},
                   {"access", e.access},
                   {"comment", e.comment}});
  }
  return out;
}

json keyMapping(const model::KeyMapping& m) {
  json in = json::array();
  for (const auto& i : m.inputs) {
    in.push_back({{"childKey", i.childKey},
                  {"parentKey", i.parentKey ? json(*i.parentKey) : json(nullptr)},
                  {"value", i.value}});
  }
  json out = json::array();
  for (const auto& o : m.outputs) {
    out.push_back({{"childKey", o.childKey}, {"parentKey", o.parentKey}});
  }
  return {{"input", in}, {"output", out}};
}

json condition(const model::Condition* c) {
  if (c == nullptr) {
    return nullptr;
  }
  auto j = element(*c);
  j["conditionString"] = c->conditionString;
  j["pluginName"] = c->pluginName;
  j["libraryName"] = c->libraryName;
  j["enabled"] = c->enabled;
  j["blackboard"] = blackboard(c->blackboard);
  json vars = json::array();
  for (const auto* v : c->variables) {
    vars.push_back(ref(v));
  }
  j["variables"] = vars;
  json qs = json::array();
  for (const auto& q : c->quantifiers) {
    auto qj = element(q);
    qj["quantifierType"] = q.quantifierType;
    qj["scope"] = q.scopeId;
    qj["sorts"] = q.sorts;
    qs.push_back(qj);
  }
  j["quantifiers"] = qs;
  return j;
}

json bindings(const std::vector<model::VariableBinding>& bs) {
  json out = json::array();
  for (const auto& b : bs) {
    auto j = element(b);
    j["variable"] = ref(b.variable);
    j["subPlan"] = ref(b.subPlan);
    j["subVariable"] = ref(b.subVariable);
    out.push_back(j);
  }
  return out;
}

void abstractPlan(json& j, const model::AbstractPlan& p) {
  j["libraryName"] = p.libraryName;
  j["implementationName"] = p.implementationName;
  j["inheritBlackboard"] = p.inheritBlackboard;
  j["variables"] = variables(p.variables);
  j["blackboard"] = blackboard(p.blackboard);
}

json plan(const model::Plan& p) {
  auto j = element(p);
  abstractPlan(j, p);
  j["masterPlan"] = p.masterPlan;
  j["isInterface"] = p.isInterface;
  j["utilityThreshold"] = p.utilityThreshold;
  j["frequency"] = p.frequency;
  j["preCondition"] = condition(p.preCondition);
  j["runtimeCondition"] = condition(p.runtimeCondition);
  json eps = json::array();
  for (const auto& e : p.entryPoints) {
    auto ej = element(e);
    ej["task"] = ref(e.task);
    ej["minCardinality"] = e.minCardinality;
    ej["maxCardinality"] = e.maxCardinality;
    ej["successRequired"] = e.successRequired;
    ej["isDynamic"] = e.dynamic;
    ej["state"] = ref(e.state);
    ej["plan"] = p.id;
    eps.push_back(ej);
  }
  j["entryPoints"] = eps;
  json states = json::array();
  for (const auto& s : p.states) {
    auto sj = element(s);
    sj["type"] = s.kind == model::StateKind::Normal ? "State" : "TerminalState";
    if (s.terminal()) {
      sj["success"] = s.kind == model::StateKind::Success;
      sj["postCondition"] = condition(s.postCondition);
    }
    sj["entryPoint"] = ref(s.entryPoint);
    sj["parentPlan"] = p.id;
    json uses = json::array();
    for (const auto& u : s.uses) {
      auto uj = element(u);
      uj["abstractPlan"] = ref(u.abstractPlan);
      // Constant key-mapping inputs are parameters too; only the others are written twice.
      json params = json::object();
      for (const auto& [k, v] : u.parameters) {
        const std::string& key = k;  // clang 14 cannot capture structured bindings
        const bool fromMapping =
            std::any_of(u.keyMapping.inputs.begin(), u.keyMapping.inputs.end(),
                        [&key](const auto& in) { return !in.parentKey && in.childKey == key; });
        if (!fromMapping) {
          params[k] = v;
        }
      }
      uj["configuration"] = params.empty() && u.configurationName.empty()
                                ? json(nullptr)
                                : json{{"name", u.configurationName}, {"parameters", params}};
      uj["keyMapping"] = keyMapping(u.keyMapping);
      uses.push_back(uj);
    }
    sj["confAbstractPlanWrappers"] = uses;
    sj["variableBindings"] = bindings(s.bindings);
    json out = json::array();
    for (const auto* t : s.outTransitions) {
      out.push_back(ref(t));
    }
    json in = json::array();
    for (const auto* t : s.inTransitions) {
      in.push_back(ref(t));
    }
    sj["outTransitions"] = out;
    sj["inTransitions"] = in;
    states.push_back(sj);
  }
  j["states"] = states;
  json transitions = json::array();
  for (const auto& t : p.transitions) {
    auto tj = element(t);
    tj["inState"] = ref(t.from);
    tj["outState"] = ref(t.to);
    if (t.condition != nullptr && t.condition != t.preCondition) {
      tj["condition"] = t.condition->id;
    }
    tj["preCondition"] = condition(t.preCondition);
    tj["synchronisation"] = ref(t.synchronisation);
    tj["keyMapping"] = keyMapping(t.keyMapping);
    transitions.push_back(tj);
  }
  j["transitions"] = transitions;
  json syncs = json::array();
  for (const auto& s : p.synchronisations) {
    auto sj = element(s);
    sj["plan"] = p.id;
    json ts = json::array();
    for (const auto* t : s.transitions) {
      ts.push_back(ref(t));
    }
    sj["syncedTransitions"] = ts;
    sj["talkTimeout"] = s.talkTimeout.count();
    sj["syncTimeout"] = s.syncTimeout.count();
    sj["failOnSyncTimeout"] = s.failOnSyncTimeout;
    syncs.push_back(sj);
  }
  j["synchronisations"] = syncs;
  return j;
}

}  // namespace

json CanonicalWriter::toJson(const model::Model& m) const {
  json doc = {{"format", kFormat}, {"version", kVersion}};
  json repos = json::array();
  for (const auto* r : sortedById(m.taskRepositories())) {
    auto j = element(*r);
    json tasks = json::array();
    for (const auto& t : r->tasks) {
      auto tj = element(t);
      tj["taskRepository"] = r->id;
      tasks.push_back(tj);
    }
    j["tasks"] = tasks;
    repos.push_back(j);
  }
  doc["taskRepositories"] = repos;
  json roleSets = json::array();
  for (const auto* s : sortedById(m.roleSets())) {
    auto j = element(*s);
    j["defaultPriority"] = s->defaultPriority;
    j["defaultRoleSet"] = s->defaultRoleSet;
    json roles = json::array();
    for (const auto& r : s->roles) {
      auto rj = element(r);
      json prios = json::object();
      for (const auto& [task, prio] : r.taskPriorities) {
        prios[std::to_string(task->id)] = prio;
      }
      rj["taskPriorities"] = prios;
      rj["characteristics"] = r.characteristics;
      rj["roleSet"] = s->id;
      roles.push_back(rj);
    }
    j["roles"] = roles;
    roleSets.push_back(j);
  }
  doc["roleSets"] = roleSets;
  json condRepos = json::array();
  for (const auto* r : sortedById(m.conditionRepositories())) {
    auto j = element(*r);
    json conds = json::array();
    for (const auto& c : r->conditions) {
      auto cj = condition(&c);
      cj["conditionRepository"] = r->id;
      conds.push_back(cj);
    }
    j["conditions"] = conds;
    condRepos.push_back(j);
  }
  doc["conditionRepositories"] = condRepos;
  json behaviours = json::array();
  for (const auto* b : sortedById(m.behaviours())) {
    auto j = element(*b);
    abstractPlan(j, *b);
    j["frequency"] = b->frequency;
    j["deferring"] = b->deferringMs;
    j["eventDriven"] = b->eventDriven;
    j["preCondition"] = condition(b->preCondition);
    j["runtimeCondition"] = condition(b->runtimeCondition);
    j["postCondition"] = condition(b->postCondition);
    behaviours.push_back(j);
  }
  doc["behaviours"] = behaviours;
  json placeholders = json::array();
  for (const auto* p : sortedById(m.placeholders())) {
    auto j = element(*p);
    abstractPlan(j, *p);
    placeholders.push_back(j);
  }
  doc["placeholders"] = placeholders;
  json types = json::array();
  for (const auto* t : sortedById(m.planTypes())) {
    auto j = element(*t);
    abstractPlan(j, *t);
    json plans = json::array();
    for (const auto& a : t->plans) {
      auto aj = element(a);
      aj["plan"] = ref(a.plan);
      aj["activated"] = a.activated;
      plans.push_back(aj);
    }
    j["annotatedPlans"] = plans;
    j["variableBindings"] = bindings(t->bindings);
    types.push_back(j);
  }
  doc["planTypes"] = types;
  json plans = json::array();
  for (const auto* p : sortedById(m.plans())) {
    plans.push_back(plan(*p));
  }
  doc["plans"] = plans;
  return doc;
}

void CanonicalWriter::write(const model::Model& model, const std::filesystem::path& file) const {
  std::ofstream out(file);
  if (!out) {
    throw SystemError("cannot write the file", Location{file.string()});
  }
  out << toJson(model).dump(2) << "\n";
  if (!out) {
    throw SystemError("writing failed", Location{file.string()});
  }
}

}  // namespace knowteam::engine::io
