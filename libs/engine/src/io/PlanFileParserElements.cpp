// PlanFileParser: the other files — behaviours, plantypes, placeholders, task repositories, role
// sets, condition repositories and 2020 configurations.
#include "PlanFileParser.hpp"
#include "PlanFileParserSupport.hpp"

namespace knowteam::engine::io::detail {

using model::ElementKind;
using nlohmann::json;

void PlanFileParser::parseBehaviour(const json& j, const std::string& path) {
  JsonFields f(j, path, context_,
               {"id", "name", "comment", "relativeDirectory", "variables", "frequency", "deferring",
                "eventDriven", "preCondition", "runtimeCondition", "postCondition", "blackboard",
                "implementationName", "inheritBlackboard", "isInterface", "libraryName"});
  if (!f.valid()) {
    return;
  }
  auto& b = builder_.add(std::make_unique<model::Behaviour>());
  parseAbstractPlanCommon(f, b);
  b.frequency = static_cast<int>(f.integer("frequency", 30));
  b.deferringMs = static_cast<int>(f.integer("deferring", 0));
  b.eventDriven = f.boolean("eventDriven", false);
  f.boolean("isInterface", false);
  if (b.frequency < 0) {
    f.error("frequency", "negative frequency " + std::to_string(b.frequency));
  }
  if (b.deferringMs < 0) {
    f.error("deferring", "negative deferring " + std::to_string(b.deferringMs));
  }
  b.preCondition = parseInlineCondition(f.value("preCondition"), f.at("preCondition"),
                                        model::ConditionRole::Pre);
  b.runtimeCondition = parseInlineCondition(f.value("runtimeCondition"), f.at("runtimeCondition"),
                                            model::ConditionRole::Runtime);
  b.postCondition = parseInlineCondition(f.value("postCondition"), f.at("postCondition"),
                                         model::ConditionRole::Post);
  index(b, ElementKind::Behaviour, path);
  for (std::size_t i = 0; i < b.variables.size(); ++i) {
    index(b.variables[i], ElementKind::Variable, item(path, "variables", i));
  }
}

void PlanFileParser::parsePlanType(const json& j, const std::string& path) {
  JsonFields f(
      j, path, context_,
      {"id", "name", "comment", "relativeDirectory", "annotatedPlans", "variableBindings",
       "variables", "blackboard", "libraryName", "implementationName", "inheritBlackboard"});
  if (!f.valid()) {
    return;
  }
  auto& t = builder_.add(std::make_unique<model::PlanType>());
  parseAbstractPlanCommon(f, t);
  if (const auto* plans = f.array("annotatedPlans")) {
    t.plans.reserve(plans->size());
    for (std::size_t i = 0; i < plans->size(); ++i) {
      JsonFields a((*plans)[i], item(path, "annotatedPlans", i), context_,
                   {"id", "name", "comment", "activated", "plan"});
      if (!a.valid()) {
        continue;
      }
      auto& ap = t.plans.emplace_back();
      ap.id = a.id().value_or(0);
      ap.name = a.string("name");
      ap.comment = a.string("comment");
      ap.file = context_.file;
      ap.activated = a.boolean("activated", true);
      auto* target = &ap;
      if (const auto* p = a.value("plan")) {
        reference(
            a.at("plan"), ap.id, *p, {ElementKind::Plan},
            [target](const model::Element* e, ElementKind) { target->plan = as<model::Plan>(e); });
      } else {
        a.error("plan", "annotated plan without plan");
      }
      index(ap, ElementKind::AnnotatedPlan, item(path, "annotatedPlans", i));
    }
  }
  parseBindings(f.array("variableBindings"), f.at("variableBindings"), t.bindings);
  index(t, ElementKind::PlanType, path);
  for (std::size_t i = 0; i < t.variables.size(); ++i) {
    index(t.variables[i], ElementKind::Variable, item(path, "variables", i));
  }
}

void PlanFileParser::parsePlaceholder(const json& j, const std::string& path) {
  JsonFields f(j, path, context_,
               {"id", "name", "comment", "blackboard", "variables", "libraryName",
                "implementationName", "relativeDirectory", "inheritBlackboard"});
  if (!f.valid()) {
    return;
  }
  auto& p = builder_.add(std::make_unique<model::Placeholder>());
  parseAbstractPlanCommon(f, p);
  index(p, ElementKind::Placeholder, path);
}

void PlanFileParser::parseTaskRepository(const json& j, const std::string& path) {
  JsonFields f(j, path, context_, {"id", "name", "comment", "relativeDirectory", "tasks"});
  if (!f.valid()) {
    return;
  }
  auto& repo = builder_.add(std::make_unique<model::TaskRepository>());
  repo.id = f.id().value_or(0);
  repo.name = f.string("name");
  repo.comment = f.string("comment");
  repo.file = context_.file;
  f.string("relativeDirectory");
  if (const auto* tasks = f.array("tasks")) {
    repo.tasks.reserve(tasks->size());
    for (std::size_t i = 0; i < tasks->size(); ++i) {
      JsonFields t((*tasks)[i], item(path, "tasks", i), context_,
                   {"id", "name", "comment", "taskRepository"});
      if (!t.valid()) {
        continue;
      }
      auto& task = repo.tasks.emplace_back();
      task.id = t.id().value_or(0);
      task.name = t.string("name");
      task.comment = t.string("comment");
      task.file = context_.file;
      task.repository = &repo;
      if (const auto* r = t.value("taskRepository"); r != nullptr && toElementId(*r) != repo.id) {
        t.error("taskRepository", "task names repository " + r->dump() +
                                      " but is inside repository " + std::to_string(repo.id));
      }
      index(task, ElementKind::Task, item(path, "tasks", i));
    }
  }
  index(repo, ElementKind::TaskRepository, path);
}

void PlanFileParser::parseRoleSet(const json& j, const std::string& path) {
  JsonFields f(
      j, path, context_,
      {"id", "name", "comment", "relativeDirectory", "defaultPriority", "defaultRoleSet", "roles"});
  if (!f.valid()) {
    return;
  }
  auto& set = builder_.add(std::make_unique<model::RoleSet>());
  set.id = f.id().value_or(0);
  set.name = f.string("name");
  set.comment = f.string("comment");
  set.file = context_.file;
  set.defaultPriority = f.number("defaultPriority", 0.5);
  set.defaultRoleSet = f.boolean("defaultRoleSet", false);
  f.string("relativeDirectory");
  if (const auto* roles = f.array("roles")) {
    set.roles.reserve(roles->size());
    for (std::size_t i = 0; i < roles->size(); ++i) {
      const std::string rolePath = item(path, "roles", i);
      JsonFields r((*roles)[i], rolePath, context_,
                   {"id", "name", "comment", "taskPriorities", "characteristics", "roleSet"});
      if (!r.valid()) {
        continue;
      }
      auto& role = set.roles.emplace_back();
      role.id = r.id().value_or(0);
      role.name = r.string("name");
      role.comment = r.string("comment");
      role.file = context_.file;
      role.roleSet = &set;
      if (const auto* rs = r.value("roleSet"); rs != nullptr && toElementId(*rs) != set.id) {
        r.error("roleSet", "role names role set " + rs->dump() + " but is inside role set " +
                               std::to_string(set.id));
      }
      if (const auto* prios = r.object("taskPriorities")) {
        auto* target = &role;
        for (const auto& [key, value] : prios->items()) {
          const std::string at = r.at("taskPriorities") + "/" + key;
          if (!value.is_number()) {
            context_.error(role.id, at, "task priority must be a number");
            continue;
          }
          const double priority = value.get<double>();
          reference(at, role.id, json(key), {ElementKind::Task},
                    [target, priority](const model::Element* e, ElementKind) {
                      target->taskPriorities[as<model::Task>(e)] = priority;
                    });
        }
      }
      if (const auto* chars = r.array("characteristics")) {
        for (const auto& c : *chars) {
          if (c.is_string()) {
            role.characteristics.push_back(c.get<std::string>());
          } else if (c.is_object() && c.contains("name") && c["name"].is_string()) {
            role.characteristics.push_back(c["name"].get<std::string>());
          }
        }
      }
      index(role, ElementKind::Role, rolePath);
    }
  }
  index(set, ElementKind::RoleSet, path);
}

void PlanFileParser::parseConditionRepository(const json& j, const std::string& path) {
  JsonFields f(j, path, context_, {"id", "name", "comment", "conditions"});
  if (!f.valid()) {
    return;
  }
  auto& repo = builder_.add(std::make_unique<model::ConditionRepository>());
  repo.id = f.id().value_or(0);
  repo.name = f.string("name");
  repo.comment = f.string("comment");
  repo.file = context_.file;
  if (const auto* conds = f.array("conditions")) {
    repo.conditions.reserve(conds->size());
    for (std::size_t i = 0; i < conds->size(); ++i) {
      const std::string condPath = item(path, "conditions", i);
      JsonFields c((*conds)[i], condPath, context_,
                   {"id", "name", "comment", "blackboard", "conditionRepository", "libraryName",
                    "conditionString", "pluginName", "variables", "quantifiers", "enabled"});
      if (!c.valid()) {
        continue;
      }
      auto& cond = repo.conditions.emplace_back();
      cond.role = model::ConditionRole::Repository;
      fillCondition(c, cond);
      if (const auto* r = c.value("conditionRepository");
          r != nullptr && toElementId(*r) != repo.id) {
        c.error("conditionRepository", "condition names repository " + r->dump() +
                                           " but is inside repository " + std::to_string(repo.id));
      }
      if (cond.name.empty()) {
        c.error("name", "repository condition without a name");
      }
      indexConditionTree(cond, condPath);
    }
  }
  index(repo, ElementKind::ConditionRepository, path);
}

void PlanFileParser::parseConfigurationFile(const json& j, const std::string& path) {
  JsonFields f(j, path, context_, {"id", "name", "comment", "relativeDirectory", "parameters"});
  if (!f.valid()) {
    return;
  }
  Configuration c;
  c.id = f.id().value_or(0);
  c.name = f.string("name");
  c.comment = f.string("comment");
  c.file = context_.file;
  f.string("relativeDirectory");
  if (const auto* params = f.object("parameters")) {
    for (const auto& [k, v] : params->items()) {
      c.parameters[k] = v;
    }
  }
  if (builder_.view().find(c.id) != nullptr || configurations_.count(c.id) > 0) {
    f.error("id", "duplicate id: configuration '" + c.name + "'");
    return;
  }
  configurations_.emplace(c.id, std::move(c));
}

}  // namespace knowteam::engine::io::detail
