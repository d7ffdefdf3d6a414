#pragma once

// Small hand-made ALICA programs for tests, written in the 2023 JSON format and loaded through
// the real loader. References are plain ids. Tasks: 2 "T", 3 "U". Repository conditions by name:
// 11 AnyChildSuccess, 12 AnyChildFailure, 13 AlwaysTrue, 14 AlwaysFalse, 15 IsSet, 16
// AllChildSuccess, 17 AllChildFailure.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "knowteam/engine/io/PlanLoader.hpp"

namespace knowteam::engine::testing {

using nlohmann::json;

inline constexpr long kTaskT = 2;
inline constexpr long kTaskU = 3;
inline constexpr long kAnyChildSuccess = 11;
inline constexpr long kAnyChildFailure = 12;
inline constexpr long kAlwaysTrue = 13;
inline constexpr long kAlwaysFalse = 14;
inline constexpr long kIsSet = 15;
inline constexpr long kAllChildSuccess = 16;

// An inline condition checking that the world blackboard has `key` (the IsSet standard condition).
inline json isSet(long id, const std::string& key) {
  return {{"id", id}, {"name", "IsSet"}, {"conditionString", key}};
}

class PlanSet {
 public:
  json& plan(long id, const std::string& name, bool master = false, json pre = nullptr,
             json runtime = nullptr) {
    auto& p = plans_[id];
    p = {{"id", id},
         {"name", name},
         {"masterPlan", master},
         {"entryPoints", {}},
         {"states", json::array()},
         {"transitions", json::array()},
         {"synchronisations", json::array()},
         {"preCondition", pre},
         {"runtimeCondition", runtime}};
    p["entryPoints"] = json::array();
    return p;
  }
  void ep(long planId, long id, long stateId, long task = kTaskT, int min = 0, int max = 10,
          bool required = false) {
    plans_[planId]["entryPoints"].push_back({{"id", id},
                                             {"state", stateId},
                                             {"task", task},
                                             {"minCardinality", min},
                                             {"maxCardinality", max},
                                             {"successRequired", required},
                                             {"plan", planId}});
    entryOf_[stateId] = id;
  }
  // kind: "State", "Success" or "Failure"; uses: ids of behaviours, plans, plantypes.
  void state(long planId, long id, const std::string& name, const std::string& kind = "State",
             std::vector<long> uses = {}, json parameters = nullptr) {
    json s = {{"id", id},
              {"name", name},
              {"parentPlan", planId},
              {"type", kind == "State" ? "State" : "TerminalState"}};
    if (kind != "State") {
      s["success"] = kind == "Success";
    }
    json wrappers = json::array();
    for (auto u : uses) {
      json w = {{"id", nextId_++}, {"abstractPlan", u}};
      if (!parameters.is_null()) {
        w["configuration"] = {{"name", "cfg"}, {"parameters", parameters}};
      }
      wrappers.push_back(w);
    }
    s["confAbstractPlanWrappers"] = wrappers;
    plans_[planId]["states"].push_back(s);
  }
  // A transition guarded by a repository condition; `inputs` become its key mapping.
  void transition(long planId, long id, long from, long to, long condition,
                  json inputs = json::array(), json sync = nullptr) {
    plans_[planId]["transitions"].push_back(
        {{"id", id},
         {"inState", from},
         {"outState", to},
         {"condition", condition},
         {"synchronisation", sync},
         {"keyMapping", {{"input", inputs}, {"output", json::array()}}}});
  }
  void sync(long planId, long id, std::vector<long> transitions) {
    plans_[planId]["synchronisations"].push_back(
        {{"id", id}, {"plan", planId}, {"syncedTransitions", transitions}});
  }
  void behaviour(long id, const std::string& name, int frequency = 0, json pre = nullptr,
                 json runtime = nullptr) {
    behaviours_[id] = {{"id", id},
                       {"name", name},
                       {"frequency", frequency},
                       {"preCondition", pre},
                       {"runtimeCondition", runtime}};
  }
  void planType(long id, const std::string& name, std::vector<long> plans) {
    json alternatives = json::array();
    for (auto p : plans) {
      alternatives.push_back({{"id", nextId_++}, {"plan", p}, {"activated", true}});
    }
    planTypes_[id] = {{"id", id}, {"name", name}, {"annotatedPlans", alternatives}};
  }
  // The behaviour's or plantype's JSON, for fields the helpers above do not set (variables,
  // variableBindings).
  json& behaviourJson(long id) { return behaviours_.at(id); }
  json& planTypeJson(long id) { return planTypes_.at(id); }
  json& stateJson(long planId, long stateId) {
    for (auto& st : plans_.at(planId)["states"]) {
      if (st["id"] == stateId) {
        return st;
      }
    }
    throw std::out_of_range("no state " + std::to_string(stateId));
  }

  // Role "R" with the given task priorities.
  void role(std::map<long, double> priorities) {
    json prios = json::object();
    for (auto [task, p] : priorities) {
      prios[std::to_string(task)] = p;
    }
    roles_ = {{"id", 90},
              {"name", "roles"},
              {"defaultRoleSet", true},
              {"defaultPriority", 0.5},
              {"roles", {{{"id", 91}, {"name", "R"}, {"taskPriorities", prios}}}}};
  }

  // One more task (besides T and U).
  void task(long id, const std::string& name) { tasks_.push_back({{"id", id}, {"name", name}}); }
  // Roles of the default role set: each {"id", "name", "taskPriorities" {task id: p},
  // "characteristics" [..]}.
  void roles(json roles) {
    for (auto& r : roles) {
      json prios = json::object();
      for (auto& [task, p] : r["taskPriorities"].items()) {
        prios[task] = p;
      }
      r["taskPriorities"] = prios;
    }
    roles_ = {{"id", 90},
              {"name", "roles"},
              {"defaultRoleSet", true},
              {"defaultPriority", 0.5},
              {"roles", roles}};
  }

  std::vector<io::PlanText> texts() {
    std::vector<io::PlanText> out;
    json tasks = {{{"id", kTaskT}, {"name", "T"}}, {{"id", kTaskU}, {"name", "U"}}};
    for (const auto& t : tasks_) {
      tasks.push_back(t);
    }
    out.push_back({"tasks.tsk", json{{"id", 1}, {"name", "tasks"}, {"tasks", tasks}}.dump()});
    json conds = json::array();
    for (auto [id, name] :
         std::vector<std::pair<long, const char*>>{{kAnyChildSuccess, "AnyChildSuccess"},
                                                   {kAnyChildFailure, "AnyChildFailure"},
                                                   {kAlwaysTrue, "AlwaysTrue"},
                                                   {kAlwaysFalse, "AlwaysFalse"},
                                                   {kIsSet, "IsSet"},
                                                   {kAllChildSuccess, "AllChildSuccess"},
                                                   {17, "AllChildFailure"}}) {
      conds.push_back({{"id", id}, {"name", name}});
    }
    out.push_back(
        {"conditions.cnd", json{{"id", 10}, {"name", "conds"}, {"conditions", conds}}.dump()});
    if (!roles_.is_null()) {
      out.push_back({"roles.rst", roles_.dump()});
    }
    for (auto [id, p] : plans_) {
      // Derive the states' transition lists and entry points, as the designer writes them.
      for (auto& s : p["states"]) {
        const long sid = s["id"];
        s["inTransitions"] = json::array();
        s["outTransitions"] = json::array();
        for (const auto& t : p["transitions"]) {
          if (t["inState"] == sid) {
            s["outTransitions"].push_back(t["id"]);
          }
          if (t["outState"] == sid) {
            s["inTransitions"].push_back(t["id"]);
          }
        }
        s["entryPoint"] = entryOf_.count(sid) ? json(entryOf_[sid]) : json(nullptr);
      }
      out.push_back({p["name"].get<std::string>() + ".pml", p.dump()});
    }
    for (auto& [id, b] : behaviours_) {
      out.push_back({b["name"].get<std::string>() + ".beh", b.dump()});
    }
    for (auto& [id, t] : planTypes_) {
      out.push_back({t["name"].get<std::string>() + ".pty", t.dump()});
    }
    return out;
  }

  std::unique_ptr<model::Model> load() {
    auto result = io::PlanLoader().loadTexts(texts());
    for (const auto& d : result.diagnostics) {
      if (d.isError()) {
        ADD_FAILURE() << d.toString();
      }
    }
    return std::move(result.model);
  }

 private:
  std::map<long, json> plans_;
  std::map<long, json> behaviours_;
  std::map<long, json> planTypes_;
  std::map<long, long> entryOf_;
  json roles_;
  std::vector<json> tasks_;
  long nextId_ = 100000;
};

}  // namespace knowteam::engine::testing
