#include "PlanFileParser.hpp"

#include <filesystem>

namespace knowteam::engine::io::detail {

using model::ElementKind;
using nlohmann::json;

namespace {

std::string item(const std::string& path, std::string_view key, std::size_t i) {
  return path + "/" + std::string(key) + "/" + std::to_string(i);
}

std::string extensionOf(const std::string& file) {
  const std::string name = std::filesystem::path(file).filename().string();
  if (name.size() > 11 && name.ends_with(".plans.json")) {
    return "plans.json";
  }
  const auto dot = name.rfind('.');
  return dot == std::string::npos ? std::string() : name.substr(dot + 1);
}

// Computes 1-based line and column of a byte offset, for JSON syntax errors.
std::pair<std::size_t, std::size_t> lineColumn(const std::string& text, std::size_t offset) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

template <typename T>
const T* as(const model::Element* e) {
  return static_cast<const T*>(e);
}

const model::AbstractPlan* asAbstractPlan(const model::Element* e, ElementKind kind) {
  switch (kind) {
    case ElementKind::Plan:
      return as<model::Plan>(e);
    case ElementKind::Behaviour:
      return as<model::Behaviour>(e);
    case ElementKind::PlanType:
      return as<model::PlanType>(e);
    case ElementKind::Placeholder:
      return as<model::Placeholder>(e);
    default:
      return nullptr;
  }
}

// nlohmann's messages start with "[json.exception.parse_error.101] parse error at line ...: ".
std::string withoutExceptionPrefix(const std::string& what) {
  const auto pos = what.find(": ");
  return pos == std::string::npos ? what : what.substr(pos + 2);
}

const std::vector<ElementKind> kAbstractPlanKinds = {
    ElementKind::Plan, ElementKind::Behaviour, ElementKind::PlanType, ElementKind::Placeholder};

}  // namespace

void PlanFileParser::parseFile(const std::string& file, const std::string& text) {
  context_.file = file;
  context_.diagnostics = &diagnostics_;
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    const auto [line, column] = lineColumn(text, e.byte > 0 ? e.byte - 1 : 0);
    diagnostics_.push_back({Diagnostic::Severity::Error,
                            file,
                            std::nullopt,
                            {},
                            "invalid JSON: " + withoutExceptionPrefix(e.what()),
                            line,
                            column});
    return;
  } catch (const json::exception& e) {
    // e.g. out_of_range for a number too large for any JSON number type ("1402e89580756")
    diagnostics_.push_back({Diagnostic::Severity::Error,
                            file,
                            std::nullopt,
                            {},
                            "invalid JSON: " + withoutExceptionPrefix(e.what()),
                            0,
                            0});
    return;
  }
  parseDocument(doc, extensionOf(file));
}

void PlanFileParser::parseDocument(const json& doc, const std::string& ext) {
  if (ext == "pml") {
    parsePlan(doc, "");
  } else if (ext == "beh") {
    parseBehaviour(doc, "");
  } else if (ext == "pty") {
    parsePlanType(doc, "");
  } else if (ext == "plh") {
    parsePlaceholder(doc, "");
  } else if (ext == "tsk") {
    parseTaskRepository(doc, "");
  } else if (ext == "rst") {
    parseRoleSet(doc, "");
  } else if (ext == "cnd") {
    parseConditionRepository(doc, "");
  } else if (ext == "cfg") {
    parseConfigurationFile(doc, "");
  } else if (ext == "plans.json") {
    parseCanonical(doc);
  } else {
    context_.error(std::nullopt, "", "not a plan file (unknown extension '." + ext + "')");
  }
}

void PlanFileParser::parseCanonical(const json& doc) {
  JsonFields f(doc, "", context_,
               {"format", "version", "taskRepositories", "roleSets", "conditionRepositories",
                "behaviours", "placeholders", "planTypes", "plans"});
  if (!f.valid()) {
    return;
  }
  if (f.string("format") != "knowteam-plans") {
    f.error("format", "expected \"knowteam-plans\"");
    return;
  }
  if (const auto v = f.integer("version", 0); v != 1) {
    f.error("version", "unsupported version " + std::to_string(v) + " (this reader knows 1)");
    return;
  }
  const auto each = [&](std::string_view key, auto parse) {
    if (const auto* arr = f.array(key)) {
      for (std::size_t i = 0; i < arr->size(); ++i) {
        (this->*parse)((*arr)[i], item("", key, i));
      }
    }
  };
  each("taskRepositories", &PlanFileParser::parseTaskRepository);
  each("roleSets", &PlanFileParser::parseRoleSet);
  each("conditionRepositories", &PlanFileParser::parseConditionRepository);
  each("behaviours", &PlanFileParser::parseBehaviour);
  each("placeholders", &PlanFileParser::parsePlaceholder);
  each("planTypes", &PlanFileParser::parsePlanType);
  each("plans", &PlanFileParser::parsePlan);
}

void PlanFileParser::index(const model::Element& e, ElementKind kind, const std::string& path) {
  if (const auto* other = builder_.index(e, kind)) {
    context_.error(e.id, path,
                   std::string("duplicate id: ") + model::toString(kind) + " '" + e.name +
                       "' has the id of '" + other->name + "' in " + other->file);
  }
}

void PlanFileParser::indexConditionTree(const model::Condition& c, const std::string& path) {
  index(c, ElementKind::Condition, path);
  for (std::size_t i = 0; i < c.quantifiers.size(); ++i) {
    index(c.quantifiers[i], ElementKind::Quantifier, item(path, "quantifiers", i));
  }
}

void PlanFileParser::reference(const std::string& path, std::optional<model::ElementId> owner,
                               const json& value, std::vector<ElementKind> expected,
                               Assign assign) {
  pending_.push_back({context_.file, owner, path, value, std::move(expected), std::move(assign)});
}

void PlanFileParser::references(JsonFields& f, std::string_view key,
                                std::vector<ElementKind> expected, const Assign& each) {
  if (const auto* arr = f.array(key)) {
    for (std::size_t i = 0; i < arr->size(); ++i) {
      reference(item(f.path(), key, i), f.element(), (*arr)[i], expected, each);
    }
  }
}

void PlanFileParser::parseVariables(const json* arr, const std::string& path,
                                    std::vector<model::Variable>& out) {
  if (arr == nullptr) {
    return;
  }
  out.reserve(arr->size());
  for (std::size_t i = 0; i < arr->size(); ++i) {
    JsonFields f((*arr)[i], path + "/" + std::to_string(i), context_,
                 {"id", "name", "comment", "variableType", "type"});
    if (!f.valid()) {
      continue;
    }
    auto& v = out.emplace_back();
    v.id = f.id().value_or(0);
    v.name = f.string("name");
    v.comment = f.string("comment");
    v.type = f.string("variableType", f.string("type"));
    v.file = context_.file;
  }
}

void PlanFileParser::parseBlackboard(const json* arr, const std::string& path,
                                     std::vector<model::BlackboardEntry>& out) {
  if (arr == nullptr) {
    return;
  }
  for (std::size_t i = 0; i < arr->size(); ++i) {
    JsonFields f((*arr)[i], path + "/" + std::to_string(i), context_,
                 {"id", "key", "type", "access", "comment"});
    if (!f.valid()) {
      continue;
    }
    model::BlackboardEntry e;
    e.id = f.id().value_or(0);
    e.key = f.string("key");
    e.type = f.string("type");
    e.access = f.string("access", "protected");
    e.comment = f.string("comment");
    if (e.key.empty()) {
      f.error("key", "blackboard entry without key");
    }
    if (e.access != "input" && e.access != "output" && e.access != "protected") {
      f.error("access", "expected input, output or protected, found '" + e.access + "'");
    }
    out.push_back(std::move(e));
  }
}

void PlanFileParser::parseKeyMapping(const json* j, const std::string& path,
                                     model::KeyMapping& out) {
  if (j == nullptr) {
    return;
  }
  JsonFields f(*j, path, context_, {"input", "output"});
  if (const auto* in = f.array("input")) {
    for (std::size_t i = 0; i < in->size(); ++i) {
      JsonFields e((*in)[i], item(path, "input", i), context_, {"childKey", "parentKey", "value"});
      if (!e.valid()) {
        continue;
      }
      model::KeyMapping::Input input;
      input.childKey = e.string("childKey");
      if (e.value("parentKey") != nullptr) {
        input.parentKey = e.string("parentKey");
      }
      if (const auto* v = e.value("value")) {
        input.value = *v;
      }
      if (input.childKey.empty()) {
        e.error("childKey", "key mapping without childKey");
      }
      if (!input.parentKey && input.value.is_null()) {
        e.error("", "key mapping for '" + input.childKey + "' has neither parentKey nor value");
      }
      out.inputs.push_back(std::move(input));
    }
  }
  if (const auto* outArr = f.array("output")) {
    for (std::size_t i = 0; i < outArr->size(); ++i) {
      JsonFields e((*outArr)[i], item(path, "output", i), context_, {"childKey", "parentKey"});
      if (!e.valid()) {
        continue;
      }
      model::KeyMapping::Output output{e.string("childKey"), e.string("parentKey")};
      if (output.childKey.empty() || output.parentKey.empty()) {
        e.error("", "output key mapping needs childKey and parentKey");
      }
      out.outputs.push_back(std::move(output));
    }
  }
}

void PlanFileParser::fillCondition(JsonFields& f, model::Condition& c) {
  c.id = f.id().value_or(0);
  c.name = f.string("name");
  c.comment = f.string("comment");
  c.file = context_.file;
  c.conditionString = f.string("conditionString");
  c.pluginName = f.string("pluginName");
  c.libraryName = f.string("libraryName");
  c.enabled = f.boolean("enabled", true);
  parseBlackboard(f.array("blackboard"), f.at("blackboard"), c.blackboard);
  if (const auto* vars = f.array("variables")) {
    c.variables.reserve(vars->size());
    for (std::size_t i = 0; i < vars->size(); ++i) {
      c.variables.push_back(nullptr);
      auto* slot = &c.variables.back();
      reference(item(f.path(), "variables", i), c.id, (*vars)[i], {ElementKind::Variable},
                [slot](const model::Element* e, ElementKind) { *slot = as<model::Variable>(e); });
    }
  }
  if (const auto* qs = f.array("quantifiers")) {
    c.quantifiers.reserve(qs->size());
    for (std::size_t i = 0; i < qs->size(); ++i) {
      JsonFields q((*qs)[i], item(f.path(), "quantifiers", i), context_,
                   {"id", "name", "comment", "quantifierType", "scope", "sorts"});
      if (!q.valid()) {
        continue;
      }
      auto& quantifier = c.quantifiers.emplace_back();
      quantifier.id = q.id().value_or(0);
      quantifier.name = q.string("name");
      quantifier.comment = q.string("comment");
      quantifier.file = context_.file;
      quantifier.quantifierType = q.string("quantifierType", "all");
      if (quantifier.quantifierType != "all") {
        q.error("quantifierType",
                "unknown quantifier '" + quantifier.quantifierType + "' (ALICA knows 'all')");
      }
      if (const auto* scope = q.value("scope")) {
        auto* target = &quantifier;
        reference(q.at("scope"), quantifier.id, *scope,
                  {ElementKind::Plan, ElementKind::EntryPoint, ElementKind::State},
                  [target](const model::Element* e, ElementKind kind) {
                    target->scopeId = e->id;
                    target->scopeKind = kind;
                  });
      } else {
        q.error("scope", "quantifier without scope");
      }
      if (const auto* sorts = q.array("sorts")) {
        for (std::size_t s = 0; s < sorts->size(); ++s) {
          if ((*sorts)[s].is_string()) {
            quantifier.sorts.push_back((*sorts)[s].get<std::string>());
          } else {
            q.error("sorts", "expected strings");
          }
        }
      }
    }
  }
}

const model::Condition* PlanFileParser::parseInlineCondition(const json* j, const std::string& path,
                                                             model::ConditionRole role) {
  if (j == nullptr) {
    return nullptr;
  }
  JsonFields f(*j, path, context_,
               {"id", "name", "comment", "enabled", "conditionString", "pluginName", "variables",
                "quantifiers", "libraryName", "blackboard"});
  if (!f.valid()) {
    return nullptr;
  }
  auto c = std::make_unique<model::Condition>();
  c->role = role;
  fillCondition(f, *c);
  auto* stored = builder_.addInlineCondition(std::move(c));
  indexConditionTree(*stored, path);
  return stored;
}

void PlanFileParser::parseBindings(const json* arr, const std::string& path,
                                   std::vector<model::VariableBinding>& out) {
  if (arr == nullptr) {
    return;
  }
  out.reserve(arr->size());
  for (std::size_t i = 0; i < arr->size(); ++i) {
    JsonFields f((*arr)[i], path + "/" + std::to_string(i), context_,
                 {"id", "name", "comment", "variable", "subPlan", "subVariable"});
    if (!f.valid()) {
      continue;
    }
    auto& b = out.emplace_back();
    b.id = f.id().value_or(0);
    b.name = f.string("name");
    b.comment = f.string("comment");
    b.file = context_.file;
    auto* target = &b;
    const auto require = [&](std::string_view key, std::vector<ElementKind> kinds, Assign a) {
      if (const auto* v = f.value(key)) {
        reference(f.at(key), b.id, *v, std::move(kinds), std::move(a));
      } else {
        f.error(key, "variable binding without " + std::string(key));
      }
    };
    require("variable", {ElementKind::Variable}, [target](const model::Element* e, ElementKind) {
      target->variable = as<model::Variable>(e);
    });
    require("subPlan", kAbstractPlanKinds, [target](const model::Element* e, ElementKind k) {
      target->subPlan = asAbstractPlan(e, k);
    });
    require("subVariable", {ElementKind::Variable}, [target](const model::Element* e, ElementKind) {
      target->subVariable = as<model::Variable>(e);
    });
    index(b, ElementKind::VariableBinding, path + "/" + std::to_string(i));
  }
}

void PlanFileParser::parseAbstractPlanCommon(JsonFields& f, model::AbstractPlan& p) {
  p.id = f.id().value_or(0);
  p.name = f.string("name");
  p.comment = f.string("comment");
  p.file = context_.file;
  p.libraryName = f.string("libraryName");
  p.implementationName = f.string("implementationName");
  p.inheritBlackboard = f.boolean("inheritBlackboard", false);
  f.string("relativeDirectory");
  parseVariables(f.array("variables"), f.at("variables"), p.variables);
  parseBlackboard(f.array("blackboard"), f.at("blackboard"), p.blackboard);
  if (p.name.empty()) {
    f.error("name", std::string(model::toString(p.kind)) + " without a name");
  }
}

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
    reference(f.at("abstractPlan"), use.id, *ap, kAbstractPlanKinds,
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

void PlanFileParser::resolve() {
  for (const auto& ref : pending_) {
    resolveOne(ref);
  }
  pending_.clear();
}

void PlanFileParser::resolveOne(const PendingRef& ref) {
  ParseContext ctx{ref.file, &diagnostics_};
  std::optional<model::ElementId> id;
  std::string namedFile;
  if (ref.value.is_string()) {
    const auto text = ref.value.get<std::string>();
    const auto hash = text.rfind('#');
    const std::string idText = hash == std::string::npos ? text : text.substr(hash + 1);
    namedFile = hash == std::string::npos ? std::string() : text.substr(0, hash);
    try {
      std::size_t used = 0;
      const long long v = std::stoll(idText, &used);
      if (used == idText.size() && !idText.empty()) {
        id = v;
      }
    } catch (const std::exception&) {
    }
    if (!id) {
      ctx.error(ref.owner, ref.path,
                "malformed reference '" + text + "' (expected \"File.ext#<id>\" or an id)");
      return;
    }
  } else {
    id = toElementId(ref.value);
    if (!id) {
      ctx.error(
          ref.owner, ref.path,
          "malformed reference " + ref.value.dump() + " (expected an id or \"File.ext#<id>\")");
      return;
    }
  }
  const model::Element* target = nullptr;
  ElementKind kind{};
  const bool wantsConfiguration =
      ref.expected.size() == 1 && ref.expected[0] == ElementKind::Configuration;
  if (wantsConfiguration) {
    if (const auto it = configurations_.find(*id); it != configurations_.end()) {
      target = &it->second;
      kind = ElementKind::Configuration;
    }
  } else {
    target = builder_.view().find(*id);
    if (target != nullptr) {
      kind = *builder_.view().kindOf(*id);
    }
  }
  std::string expected;
  for (std::size_t i = 0; i < ref.expected.size(); ++i) {
    expected += (i == 0 ? "" : (i + 1 == ref.expected.size() ? " or " : ", "));
    expected += model::toString(ref.expected[i]);
  }
  if (target == nullptr) {
    ctx.error(ref.owner, ref.path,
              "dangling reference " + ref.value.dump() + ": no " + expected + " with id " +
                  std::to_string(*id) + " was loaded");
    return;
  }
  bool kindOk = false;
  for (const auto k : ref.expected) {
    kindOk = kindOk || k == kind;
  }
  if (!kindOk) {
    ctx.error(ref.owner, ref.path,
              "reference " + ref.value.dump() + " should name a " + expected + ", but " +
                  std::to_string(*id) + " is the " + model::toString(kind) + " '" + target->name +
                  "' in " + target->file);
    return;
  }
  if (!namedFile.empty()) {
    const auto named = std::filesystem::path(namedFile).filename();
    const auto actual = std::filesystem::path(target->file).filename();
    if (named != actual) {
      ctx.error(ref.owner, ref.path,
                "reference " + ref.value.dump() + " names file " + named.string() + ", but " +
                    model::toString(kind) + " " + std::to_string(*id) + " is in " + target->file);
      return;
    }
  }
  ref.assign(target, kind);
}

}  // namespace knowteam::engine::io::detail
