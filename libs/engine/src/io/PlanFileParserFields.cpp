// PlanFileParser: the fields several kinds of element share (variables, blackboards, key mappings,
// conditions, bindings, the common part of abstract plans).
#include "PlanFileParser.hpp"
#include "PlanFileParserSupport.hpp"

namespace knowteam::engine::io::detail {

using model::ElementKind;
using nlohmann::json;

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
    require("subPlan", abstractPlanKinds(), [target](const model::Element* e, ElementKind k) {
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

}  // namespace knowteam::engine::io::detail
