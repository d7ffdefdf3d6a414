#include "knowteam/studio/PlanFolder.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "knowteam/core/Error.hpp"
#include "knowteam/engine/io/CanonicalWriter.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"

namespace knowteam::studio {

namespace fs = std::filesystem;
using engine::io::Diagnostic;
using engine::io::PlanLoader;
using engine::io::PlanText;
using engine::model::ElementId;
using nlohmann::json;

namespace {

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw SystemError("cannot read " + file.string());
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeText(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  const fs::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) {
      throw SystemError("cannot write " + temporary.string());
    }
  }
  fs::rename(temporary, file);
}

std::string kindOfFile(const fs::path& file) {
  const std::string name = file.filename().string();
  if (name.ends_with(".plans.json"))
    return "model";
  static const std::map<std::string, std::string> kinds = {
      {".pml", "plan"},        {".beh", "behaviour"},    {".pty", "plantype"},
      {".tsk", "tasks"},       {".rst", "roleset"},      {".cnd", "conditions"},
      {".plh", "placeholder"}, {".cfg", "configuration"}};
  const auto it = kinds.find(file.extension().string());
  return it == kinds.end() ? "other" : it->second;
}

// A reference in a designer file: a bare integer, "<id>", "#<id>" or "File.ext#<id>".
std::optional<ElementId> referencedId(const json& value) {
  if (value.is_number_integer()) {
    return value.get<ElementId>();
  }
  if (!value.is_string()) {
    return std::nullopt;
  }
  const std::string& s = value.get_ref<const std::string&>();
  const auto hash = s.rfind('#');
  const std::string digits = hash == std::string::npos ? s : s.substr(hash + 1);
  if (digits.empty() || digits.size() > 19 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  try {
    return static_cast<ElementId>(std::stoll(digits));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// Fields that use another element (not the back-references that only say where a part lives).
bool isUseField(const std::string& key, const std::string& parentKey) {
  static const std::set<std::string> uses = {
      "task", "abstractPlan", "condition", "subPlan", "subVariable", "variable", "synchronisation"};
  if (uses.count(key) > 0)
    return true;
  // A plantype's annotated plans name their plan as "plan"; entry points' "plan" is a
  // back-reference.
  return key == "plan" && parentKey == "annotatedPlans";
}

struct Walker {
  const std::string& file;
  ElementId wanted;
  bool anyId;  // collect every use whatever it names (usesOfFile filters afterwards)
  std::vector<std::pair<ElementId, ElementUse>>& out;

  void walk(const json& node, const std::string& pointer, const std::string& parentKey,
            ElementId holder, const std::string& holderName) {
    if (node.is_object()) {
      ElementId here = holder;
      std::string hereName = holderName;
      if (const auto it = node.find("id"); it != node.end() && it->is_number_integer()) {
        here = it->get<ElementId>();
        const auto n = node.find("name");
        hereName = n != node.end() && n->is_string() ? n->get<std::string>() : std::string();
      }
      for (const auto& [key, value] : node.items()) {
        const std::string p = pointer + "/" + key;
        if (key == "taskPriorities" && value.is_object()) {
          for (const auto& [ref, priority] : value.items()) {
            (void)priority;
            consider(json(ref), p + "/" + ref, here, hereName, "taskPriorities");
          }
          continue;
        }
        if (isUseField(key, parentKey)) {
          consider(value, p, here, hereName, key);
          continue;
        }
        walk(value, p, key, here, hereName);
      }
    } else if (node.is_array()) {
      for (std::size_t i = 0; i < node.size(); ++i) {
        walk(node[i], pointer + "/" + std::to_string(i), parentKey, holder, holderName);
      }
    }
  }

  void consider(const json& value, const std::string& pointer, ElementId holder,
                const std::string& holderName, const std::string& field) {
    if (value.is_object() || value.is_array()) {
      walk(value, pointer, field, holder, holderName);
      return;
    }
    const auto id = referencedId(value);
    if (id && (anyId || *id == wanted)) {
      out.emplace_back(*id, ElementUse{file, pointer, holder, holderName, field});
    }
  }
};

void collectIds(const json& node, std::set<ElementId>& ids) {
  if (node.is_object()) {
    if (const auto it = node.find("id"); it != node.end() && it->is_number_integer()) {
      ids.insert(it->get<ElementId>());
    }
    for (const auto& [key, value] : node.items()) {
      (void)key;
      collectIds(value, ids);
    }
  } else if (node.is_array()) {
    for (const auto& value : node)
      collectIds(value, ids);
  }
}

json elementSummary(const json& doc, const std::string& kind) {
  json elements = json::array();
  auto add = [&](const json& list, const char* what) {
    if (!list.is_array())
      return;
    for (const auto& e : list) {
      if (e.is_object() && e.contains("id")) {
        elements.push_back({{"id", e["id"]}, {"name", e.value("name", "")}, {"kind", what}});
      }
    }
  };
  if (kind == "tasks")
    add(doc.value("tasks", json()), "task");
  if (kind == "roleset")
    add(doc.value("roles", json()), "role");
  if (kind == "conditions")
    add(doc.value("conditions", json()), "condition");
  return elements;
}

// The element with this id in the canonical document of the whole model.
std::optional<json> canonicalElement(const json& model, ElementId id) {
  for (const char* collection : {"plans", "behaviours", "planTypes", "taskRepositories", "roleSets",
                                 "conditionRepositories", "placeholders"}) {
    const auto it = model.find(collection);
    if (it == model.end() || !it->is_array())
      continue;
    for (const auto& e : *it) {
      if (e.value("id", ElementId{0}) == id)
        return e;
    }
  }
  return std::nullopt;
}

}  // namespace

PlanFolder::PlanFolder(fs::path root) : root_(fs::weakly_canonical(std::move(root))) {
  if (!fs::is_directory(root_)) {
    throw InputError("plan folder " + root_.string() + ": no such directory");
  }
}

fs::path PlanFolder::resolve(const std::string& relative, bool mustExist) const {
  const fs::path rel = fs::path(relative).lexically_normal();
  if (relative.empty() || rel.is_absolute() || rel.empty() || *rel.begin() == "..") {
    throw InputError("path '" + relative + "' is not inside the plan folder");
  }
  const fs::path full = root_ / rel;
  if (mustExist && !fs::is_regular_file(full)) {
    throw InputError("no file '" + relative + "' in the plan folder");
  }
  return full;
}

std::vector<std::pair<std::string, json>> PlanFolder::parsedFiles() const {
  std::vector<std::pair<std::string, json>> files;
  for (const auto& file : PlanLoader::findFiles({root_})) {
    const std::string rel = fs::relative(file, root_).generic_string();
    json doc = json::parse(readText(file), nullptr, false);
    files.emplace_back(rel, doc.is_discarded() ? json() : std::move(doc));
  }
  return files;
}

json PlanFolder::tree() const {
  json files = json::array();
  for (const auto& [rel, doc] : parsedFiles()) {
    const std::string kind = kindOfFile(rel);
    json entry = {{"path", rel}, {"kind", kind}, {"valid", !doc.is_null()}};
    if (doc.is_object()) {
      entry["id"] = doc.value("id", json());
      entry["name"] = doc.value("name", fs::path(rel).stem().string());
      entry["elements"] = elementSummary(doc, kind);
    } else {
      entry["name"] = fs::path(rel).stem().string();
      entry["elements"] = json::array();
    }
    files.push_back(std::move(entry));
  }
  return {{"root", root_.string()}, {"files", std::move(files)}};
}

std::string PlanFolder::read(const std::string& relative) const {
  return readText(resolve(relative, true));
}

json PlanFolder::layout(const std::string& relative) const {
  const fs::path file = resolve(relative, false).replace_extension(".pmlex");
  if (!fs::is_regular_file(file))
    return nullptr;
  json doc = json::parse(readText(file), nullptr, false);
  return doc.is_discarded() ? json() : doc;
}

std::vector<Diagnostic> PlanFolder::validate(
    const std::optional<std::pair<std::string, std::string>>& draft) const {
  std::vector<PlanText> texts;
  bool draftPlaced = false;
  for (const auto& file : PlanLoader::findFiles({root_})) {
    const std::string rel = fs::relative(file, root_).generic_string();
    if (draft && draft->first == rel) {
      texts.push_back({rel, draft->second});
      draftPlaced = true;
    } else {
      texts.push_back({rel, readText(file)});
    }
  }
  if (draft && !draftPlaced) {
    resolve(draft->first, false);
    texts.push_back({draft->first, draft->second});
  }
  return PlanLoader().loadTexts(texts).diagnostics;
}

SaveOutcome PlanFolder::save(const std::string& relative, const json& document,
                             const json& layout) const {
  const fs::path file = resolve(relative, false);
  if (!PlanLoader::isPlanFile(file)) {
    throw InputError("'" + relative +
                     "' is not a plan file (.pml, .beh, .pty, .tsk, .rst, .cnd, .plh)");
  }
  if (!document.is_object() || !document.contains("id")) {
    throw InputError(relative + ": the document must be a JSON object with an id");
  }
  const std::string rel = fs::relative(file, root_).generic_string();
  SaveOutcome outcome{rel, false, {}};
  std::string text = document.dump(2) + "\n";

  // Canonical when the whole folder loads with this document, and the canonical shape is read
  // back without new findings (it keeps the 2023-24 shapes, which every designer file accepts).
  std::vector<PlanText> texts;
  for (const auto& f : PlanLoader::findFiles({root_})) {
    const std::string r = fs::relative(f, root_).generic_string();
    if (r != rel)
      texts.push_back({r, readText(f)});
  }
  texts.push_back({rel, text});
  auto loaded = PlanLoader().loadTexts(texts);
  outcome.diagnostics = loaded.diagnostics;
  if (loaded.ok()) {
    const json model = engine::io::CanonicalWriter().toJson(*loaded.model);
    if (auto element = canonicalElement(model, document["id"].get<ElementId>())) {
      const std::string canonicalText = element->dump(2) + "\n";
      texts.back().text = canonicalText;
      auto again = PlanLoader().loadTexts(texts);
      if (again.ok() && again.diagnostics.size() <= loaded.diagnostics.size()) {
        text = canonicalText;
        outcome.canonical = true;
        outcome.diagnostics = again.diagnostics;
      }
    }
  }
  writeText(file, text);
  if (!layout.is_null()) {
    fs::path layoutFile = file;
    layoutFile.replace_extension(".pmlex");
    writeText(layoutFile, layout.dump(2) + "\n");
  }
  return outcome;
}

std::vector<ElementUse> PlanFolder::whereUsed(ElementId id) const {
  std::vector<std::pair<ElementId, ElementUse>> found;
  for (const auto& [rel, doc] : parsedFiles()) {
    Walker{rel, id, false, found}.walk(doc, "", "", 0, "");
  }
  std::vector<ElementUse> uses;
  for (auto& [what, use] : found) {
    (void)what;
    uses.push_back(std::move(use));
  }
  return uses;
}

std::vector<ElementUse> PlanFolder::usesOfFile(const std::string& relative) const {
  const std::string rel = fs::relative(resolve(relative, true), root_).generic_string();
  std::set<ElementId> defined;
  const auto files = parsedFiles();
  for (const auto& [r, doc] : files) {
    if (r == rel)
      collectIds(doc, defined);
  }
  std::vector<std::pair<ElementId, ElementUse>> found;
  for (const auto& [r, doc] : files) {
    if (r != rel)
      Walker{r, 0, true, found}.walk(doc, "", "", 0, "");
  }
  std::vector<ElementUse> uses;
  for (auto& [what, use] : found) {
    if (defined.count(what) > 0)
      uses.push_back(std::move(use));
  }
  return uses;
}

std::vector<ElementUse> PlanFolder::remove(const std::string& relative) const {
  auto uses = usesOfFile(relative);
  if (!uses.empty())
    return uses;
  const fs::path file = resolve(relative, true);
  fs::remove(file);
  fs::path layoutFile = file;
  layoutFile.replace_extension(".pmlex");
  fs::remove(layoutFile);
  return {};
}

json PlanFolder::toJson(const Diagnostic& d) {
  json j = {{"severity", d.isError() ? "error" : "warning"},
            {"file", d.file},
            {"pointer", d.path},
            {"reason", d.reason},
            {"text", d.toString()}};
  j["element"] = d.element ? json(*d.element) : json();
  if (d.line > 0) {
    j["line"] = d.line;
    j["column"] = d.column;
  }
  return j;
}

json PlanFolder::toJson(const ElementUse& use) {
  return {{"file", use.file},
          {"pointer", use.pointer},
          {"holder", use.holder},
          {"holderName", use.holderName},
          {"field", use.field}};
}

}  // namespace knowteam::studio
