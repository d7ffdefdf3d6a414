#pragma once

// Parses the JSON of plan files (both designer generations and the canonical document) into a
// ModelBuilder, collecting every problem, then resolves the references between elements.
#include <nlohmann/json.hpp>

#include <deque>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "JsonFields.hpp"
#include "knowteam/engine/model/ModelBuilder.hpp"

namespace knowteam::engine::io::detail {

class PlanFileParser {
 public:
  PlanFileParser(model::ModelBuilder& builder, std::vector<Diagnostic>& diagnostics)
      : builder_(builder), diagnostics_(diagnostics) {}

  // Parses one file's text; its kind comes from the extension of `file`.
  void parseFile(const std::string& file, const std::string& text);
  // Resolves every reference collected so far. Call once, after the last file.
  void resolve();

 private:
  using Assign = std::function<void(const model::Element*, model::ElementKind)>;
  struct PendingRef {
    std::string file;
    std::optional<model::ElementId> owner;
    std::string path;
    nlohmann::json value;
    std::vector<model::ElementKind> expected;
    Assign assign;
  };
  // A 2020 .cfg file: parameters shared by several occurrences. Lives only while loading; its
  // parameters are copied into each AbstractPlanUse that names it.
  struct Configuration : model::Element {
    std::map<std::string, nlohmann::json> parameters;
  };

  void parseDocument(const nlohmann::json& doc, const std::string& extension);
  void parseCanonical(const nlohmann::json& doc);
  void parsePlan(const nlohmann::json& j, const std::string& path);
  void parseBehaviour(const nlohmann::json& j, const std::string& path);
  void parsePlanType(const nlohmann::json& j, const std::string& path);
  void parsePlaceholder(const nlohmann::json& j, const std::string& path);
  void parseTaskRepository(const nlohmann::json& j, const std::string& path);
  void parseRoleSet(const nlohmann::json& j, const std::string& path);
  void parseConditionRepository(const nlohmann::json& j, const std::string& path);
  void parseConfigurationFile(const nlohmann::json& j, const std::string& path);

  void parseEntryPoint(const nlohmann::json& j, const std::string& path, model::Plan& plan);
  void parseState(const nlohmann::json& j, const std::string& path, model::Plan& plan);
  void parseUse(const nlohmann::json& j, const std::string& path, model::AbstractPlanUse& use);
  void parseTransition(const nlohmann::json& j, const std::string& path, model::Plan& plan);
  void parseSynchronisation(const nlohmann::json& j, const std::string& path, model::Plan& plan);
  // Inline condition of a plan, behaviour, state or transition; nullptr for null.
  const model::Condition* parseInlineCondition(const nlohmann::json* j, const std::string& path,
                                               model::ConditionRole role);
  void fillCondition(JsonFields& f, model::Condition& c);
  void parseVariables(const nlohmann::json* arr, const std::string& path,
                      std::vector<model::Variable>& out);
  void parseBlackboard(const nlohmann::json* arr, const std::string& path,
                       std::vector<model::BlackboardEntry>& out);
  void parseKeyMapping(const nlohmann::json* j, const std::string& path, model::KeyMapping& out);
  void parseBindings(const nlohmann::json* arr, const std::string& path,
                     std::vector<model::VariableBinding>& out);
  void parseAbstractPlanCommon(JsonFields& f, model::AbstractPlan& p);

  // Registers an element id; reports duplicates.
  void index(const model::Element& e, model::ElementKind kind, const std::string& path);
  void indexConditionTree(const model::Condition& c, const std::string& path);
  void reference(const std::string& path, std::optional<model::ElementId> owner,
                 const nlohmann::json& value, std::vector<model::ElementKind> expected,
                 Assign assign);
  // A list of references, e.g. outTransitions: [1, 2]
  void references(JsonFields& f, std::string_view key, std::vector<model::ElementKind> expected,
                  const std::function<void(const model::Element*, model::ElementKind)>& each);
  void resolveOne(const PendingRef& ref);

  model::ModelBuilder& builder_;
  std::vector<Diagnostic>& diagnostics_;
  ParseContext context_;
  std::vector<PendingRef> pending_;
  std::map<model::ElementId, Configuration> configurations_;
};

}  // namespace knowteam::engine::io::detail
