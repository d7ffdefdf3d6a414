#include "knowteam/worldmodel/Mappings.hpp"

#include <cctype>
#include <cmath>
#include <limits>

#include "knowteam/core/Error.hpp"
#include "knowteam/engine/runtime/Blackboard.hpp"

namespace knowteam::worldmodel {

namespace {

constexpr Duration kOneTick{1};  // an entry is valid while its age <= maxAge

bool isFieldStart(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool isFieldChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
}

// clingo's constants: _*[a-z]['A-Za-z0-9_]*
bool isConstantName(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size() && s[i] == '_') {
    ++i;
  }
  if (i == s.size() || !std::islower(static_cast<unsigned char>(s[i]))) {
    return false;
  }
  for (++i; i < s.size(); ++i) {
    const char c = s[i];
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '\'') {
      return false;
    }
  }
  return true;
}

std::string shortDump(const nlohmann::json& value) {
  auto text = value.dump();
  return text.size() > 120 ? text.substr(0, 117) + "..." : text;
}

Clingo::Symbol number(double v, std::string_view field) {
  constexpr double least = std::numeric_limits<int>::min();
  constexpr double most = std::numeric_limits<int>::max();
  if (v != std::floor(v) || v < least || v > most) {
    throw InputError("field '" + std::string(field) + "' is " + nlohmann::json(v).dump() +
                     ": clingo numbers are whole numbers of 32 bits (round it in a node, or "
                     "send a string)");
  }
  return Clingo::Number(static_cast<int>(v));
}

bool contains(Clingo::Symbol term, Clingo::Symbol part) {
  if (term == part) {
    return true;
  }
  if (term.type() != Clingo::SymbolType::Function) {
    return false;
  }
  for (const auto& a : term.arguments()) {
    if (contains(a, part)) {
      return true;
    }
  }
  return false;
}

Clingo::Symbol substitute(Clingo::Symbol term, const std::vector<Clingo::Symbol>& from,
                          const std::vector<Clingo::Symbol>& to) {
  if (term.type() != Clingo::SymbolType::Function) {
    return term;
  }
  const auto args = term.arguments();
  if (args.empty()) {
    for (std::size_t i = 0; i < from.size(); ++i) {
      if (term == from[i]) {
        return to[i];
      }
    }
    return term;
  }
  std::vector<Clingo::Symbol> out;
  out.reserve(args.size());
  for (const auto& a : args) {
    out.push_back(substitute(a, from, to));
  }
  return Clingo::Function(term.name(), {out.data(), out.size()}, term.is_positive());
}

bool isAtom(Clingo::Symbol s) {
  return s.type() == Clingo::SymbolType::Function && s.name()[0] != '\0';
}

}  // namespace

// ---- values as terms --------------------------------------------------------------------------

const nlohmann::json* fieldOf(const nlohmann::json& value, std::string_view path) {
  const nlohmann::json* at = &value;
  while (true) {
    const auto dot = path.find('.');
    const auto name = std::string(path.substr(0, dot));
    if (!at->is_object()) {
      return nullptr;
    }
    const auto it = at->find(name);
    if (it == at->end()) {
      return nullptr;
    }
    at = &*it;
    if (dot == std::string_view::npos) {
      return at;
    }
    path.remove_prefix(dot + 1);
  }
}

Clingo::Symbol toSymbol(const nlohmann::json& value, std::string_view field) {
  if (value.is_string()) {
    const auto& s = value.get_ref<const std::string&>();
    return isConstantName(s) ? Clingo::Id(s.c_str()) : Clingo::String(s.c_str());
  }
  if (value.is_boolean()) {
    return Clingo::Id(value.get<bool>() ? "true" : "false");
  }
  if (value.is_number_unsigned()) {
    const auto v = value.get<std::uint64_t>();
    return v <= static_cast<std::uint64_t>(std::numeric_limits<int>::max())
               ? Clingo::Number(static_cast<int>(v))
               : number(static_cast<double>(v), field);
  }
  if (value.is_number()) {
    return number(value.get<double>(), field);
  }
  throw InputError("field '" + std::string(field) + "' is " + shortDump(value) +
                   ": only strings, numbers and booleans become terms");
}

// ---- AtomTemplate -----------------------------------------------------------------------------

AtomTemplate AtomTemplate::parse(std::string_view text) {
  AtomTemplate t;
  t.text_ = std::string(text);
  std::string term;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '}') {
      throw InputError("atom template '" + t.text_ + "': '}' at column " + std::to_string(i + 1) +
                       " closes no placeholder");
    }
    if (text[i] != '{') {
      term += text[i];
      continue;
    }
    const auto close = text.find('}', i);
    const auto name = text.substr(i + 1, close == std::string_view::npos ? 0 : close - i - 1);
    bool valid = close != std::string_view::npos && !name.empty() && isFieldStart(name[0]) &&
                 name.back() != '.';
    for (const char c : name) {
      valid = valid && isFieldChar(c);
    }
    if (!valid) {
      throw InputError("atom template '" + t.text_ + "': '{' at column " + std::to_string(i + 1) +
                       " does not start a placeholder such as {cup} or {pose.x}");
    }
    t.placeholders_.push_back(
        Clingo::Id(("worldModelField" + std::to_string(t.fields_.size())).c_str()));
    t.fields_.emplace_back(name);
    term += t.placeholders_.back().name();
    i = close;
  }
  std::string messages;
  try {
    t.pattern_ = Clingo::parse_term(term.c_str(), [&](Clingo::WarningCode, char const* message) {
      messages += (messages.empty() ? "" : "; ") + std::string(message);
    });
  } catch (const std::exception& e) {
    throw InputError("atom template '" + t.text_ +
                     "' is not a ground term: " + (messages.empty() ? e.what() : messages));
  }
  if (!isAtom(t.pattern_)) {
    throw InputError("atom template '" + t.text_ + "' is no atom such as seen({cup},{colour})");
  }
  for (std::size_t i = 0; i < t.fields_.size(); ++i) {
    if (!contains(t.pattern_, t.placeholders_[i])) {
      throw InputError("atom template '" + t.text_ + "': placeholder {" + t.fields_[i] +
                       "} must stand for a whole term, not inside a string or after a sign");
    }
  }
  return t;
}

Clingo::Symbol AtomTemplate::instantiate(const nlohmann::json& value) const {
  std::vector<Clingo::Symbol> values;
  values.reserve(fields_.size());
  for (const auto& field : fields_) {
    const auto* v = fieldOf(value, field);
    if (!v) {
      throw InputError("atom '" + text_ + "': the entry " + shortDump(value) + " has no field '" +
                       field + "'");
    }
    values.push_back(toSymbol(*v, field));
  }
  const auto atom = substitute(pattern_, placeholders_, values);
  if (!isAtom(atom)) {
    throw InputError("atom '" + text_ + "' of " + shortDump(value) + " is " + atom.to_string() +
                     ", which is no atom");
  }
  return atom;
}

// ---- the mappings' state ----------------------------------------------------------------------

namespace detail {

void HeldAtoms::want(Clingo::Symbol atom, TimePoint time) {
  wanted_.insert(atom);
  oldestChosen_ = oldestChosen_ ? std::min(*oldestChosen_, time) : time;
}

void HeldAtoms::fail(std::string error) {
  if (firstError_.empty()) {
    firstError_ = std::move(error);
  }
}

void HeldAtoms::apply(NodeContext& context, KnowledgeTarget target, Duration maxAge) {
  std::vector<std::pair<Clingo::Symbol, bool>> changes;
  for (const auto& atom : held_) {
    if (!wanted_.count(atom)) {
      changes.emplace_back(atom, false);
    }
  }
  for (const auto& atom : wanted_) {
    if (!held_.count(atom)) {
      changes.emplace_back(atom, true);
    }
  }
  if (!changes.empty()) {
    auto& sink = context.knowledge();
    for (const auto& [atom, value] : changes) {
      target == KnowledgeTarget::External ? sink.setExternal(atom, value)
                                          : sink.setFact(atom, value);
    }
  }
  held_ = std::move(wanted_);
  wanted_.clear();
  if (oldestChosen_ && maxAge > Duration::zero()) {
    context.wakeAt(*oldestChosen_ + maxAge + kOneTick);
  }
  oldestChosen_.reset();
  if (!firstError_.empty()) {
    const auto error = std::move(firstError_);
    firstError_.clear();
    throw InputError(error);
  }
}

void BoardValue::apply(NodeContext& context, const std::string& key,
                       std::optional<std::pair<TimePoint, nlohmann::json>> newest,
                       Duration maxAge) {
  if (!newest) {
    if (written_) {
      context.blackboard().erase(key);
      written_.reset();
    }
    return;
  }
  if (maxAge > Duration::zero()) {
    context.wakeAt(newest->first + maxAge + kOneTick);
  }
  if (written_ != newest) {
    context.blackboard().set(key, newest->second);
    written_ = std::move(newest);
  }
}

}  // namespace detail

// ---- JSON mappings ----------------------------------------------------------------------------

namespace {

AtomMapping<nlohmann::json>::KeyOf jsonKey(std::string keyField) {
  if (keyField.empty()) {
    return {};
  }
  return [field = std::move(keyField)](const nlohmann::json& value) {
    const auto* v = fieldOf(value, field);
    if (!v) {
      throw InputError("the entry " + shortDump(value) + " has no key field '" + field + "'");
    }
    return v->dump();
  };
}

std::unique_ptr<Node> jsonMapping(std::string buffer, KnowledgeTarget target, std::string keyField,
                                  AtomTemplate atom) {
  return std::make_unique<AtomMapping<nlohmann::json>>(
      std::move(buffer), target, jsonKey(std::move(keyField)),
      [atom = std::move(atom)](const nlohmann::json& value) { return atom.instantiate(value); });
}

}  // namespace

std::unique_ptr<Node> externalMapping(std::string buffer, std::string keyField, AtomTemplate atom) {
  return jsonMapping(std::move(buffer), KnowledgeTarget::External, std::move(keyField),
                     std::move(atom));
}

std::unique_ptr<Node> factMapping(std::string buffer, std::string keyField, AtomTemplate atom) {
  return jsonMapping(std::move(buffer), KnowledgeTarget::Fact, std::move(keyField),
                     std::move(atom));
}

std::unique_ptr<Node> blackboardMapping(std::string buffer, std::string key) {
  return std::make_unique<BlackboardMapping<nlohmann::json>>(std::move(buffer), std::move(key));
}

}  // namespace knowteam::worldmodel
