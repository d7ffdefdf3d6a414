// PlanFileParser: files and documents, the element index, references and their resolution.
#include "PlanFileParser.hpp"

#include <filesystem>

#include "PlanFileParserSupport.hpp"

namespace knowteam::engine::io::detail {

using model::ElementKind;
using nlohmann::json;

namespace {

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

// nlohmann's messages start with "[json.exception.parse_error.101] parse error at line ...: ".
std::string withoutExceptionPrefix(const std::string& what) {
  const auto pos = what.find(": ");
  return pos == std::string::npos ? what : what.substr(pos + 2);
}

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
