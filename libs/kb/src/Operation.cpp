#include "Operation.hpp"

#include <array>
#include <utility>

#include "knowteam/core/Error.hpp"
#include "knowteam/kb/ClingoText.hpp"

namespace knowteam::kb {

namespace {

using Kind = Operation::Kind;

constexpr std::array<std::pair<Kind, const char*>, 12> kKinds{{
    {Kind::Configure, "configure"},
    {Kind::Add, "add"},
    {Kind::Ground, "ground"},
    {Kind::Assign, "assign"},
    {Kind::Release, "release"},
    {Kind::Extend, "extend"},
    {Kind::SetActive, "set-active"},
    {Kind::RegisterFilter, "register-filter"},
    {Kind::Unregister, "unregister"},
    {Kind::Lifetime, "lifetime"},
    {Kind::Teach, "teach"},
    {Kind::Forget, "forget"},
}};

const char* kindName(Kind kind) {
  for (const auto& [k, name] : kKinds) {
    if (k == kind) {
      return name;
    }
  }
  return "?";
}

nlohmann::json symbolsJson(const std::vector<Clingo::Symbol>& symbols) {
  auto out = nlohmann::json::array();
  for (auto s : symbols) {
    out.push_back(s.to_string());
  }
  return out;
}

std::vector<Clingo::Symbol> symbolsFrom(const nlohmann::json& json) {
  std::vector<Clingo::Symbol> out;
  for (const auto& s : json) {
    out.push_back(parseSymbol(s.get<std::string>(), "journal symbol"));
  }
  return out;
}

}  // namespace

const char* toString(Clingo::TruthValue value) {
  switch (value) {
    case Clingo::TruthValue::True:
      return "true";
    case Clingo::TruthValue::False:
      return "false";
    case Clingo::TruthValue::Free:
      break;
  }
  return "free";
}

Clingo::TruthValue parseTruthValue(std::string_view text) {
  if (text == "true") {
    return Clingo::TruthValue::True;
  }
  if (text == "false") {
    return Clingo::TruthValue::False;
  }
  if (text == "free") {
    return Clingo::TruthValue::Free;
  }
  throw InputError("truth value must be true, false or free, not '" + std::string(text) + "'");
}

nlohmann::json toJson(const Operation& op) {
  nlohmann::json j{{"op", kindName(op.kind)}};
  switch (op.kind) {
    case Kind::Configure:
      j["key"] = op.key;
      j["value"] = op.value;
      break;
    case Kind::Add:
      j["section"] = op.section;
      j["params"] = op.params;
      j["text"] = op.text;
      j["origin"] = op.origin;
      break;
    case Kind::Ground:
      j["parts"] = nlohmann::json::array();
      for (const auto& part : op.parts) {
        j["parts"].push_back({{"section", part.section}, {"args", symbolsJson(part.args)}});
      }
      break;
    case Kind::Assign:
      j["atom"] = op.symbols.at(0).to_string();
      j["value"] = toString(op.truth);
      break;
    case Kind::Release:
      j["atom"] = op.symbols.at(0).to_string();
      break;
    case Kind::Extend:
      j["id"] = op.id;
      j["rules"] = op.text;
      j["origin"] = op.origin;
      j["templates"] = symbolsJson(op.symbols);
      j["active"] = op.active;
      break;
    case Kind::SetActive:
      j["id"] = op.id;
      j["active"] = op.active;
      break;
    case Kind::RegisterFilter:
      j["id"] = op.id;
      j["templates"] = symbolsJson(op.symbols);
      break;
    case Kind::Unregister:
      j["id"] = op.id;
      break;
    case Kind::Lifetime:
      j["id"] = op.id;
      break;
    case Kind::Teach:
      j["section"] = op.section;
      j["text"] = op.text;
      j["origin"] = op.origin;
      j["guard"] = op.symbols.at(0).to_string();
      j["released"] = symbolsJson(op.released);
      j["note"] = op.note;
      break;
    case Kind::Forget:
      j["guard"] = op.symbols.at(0).to_string();
      j["note"] = op.note;
      break;
  }
  if (op.kind == Kind::Extend || op.kind == Kind::RegisterFilter || op.kind == Kind::Lifetime) {
    j["solves"] = op.lifetime ? nlohmann::json(*op.lifetime) : nlohmann::json(nullptr);
  }
  return j;
}

Operation operationFromJson(const nlohmann::json& j) {
  try {
    Operation op;
    const auto name = j.at("op").get<std::string>();
    bool known = false;
    for (const auto& [k, n] : kKinds) {
      if (name == n) {
        op.kind = k;
        known = true;
      }
    }
    if (!known) {
      throw InputError("unknown journal operation '" + name + "'");
    }
    switch (op.kind) {
      case Kind::Configure:
        op.key = j.at("key").get<std::string>();
        op.value = j.at("value").get<std::string>();
        break;
      case Kind::Add:
        op.section = j.at("section").get<std::string>();
        op.params = j.at("params").get<std::vector<std::string>>();
        op.text = j.at("text").get<std::string>();
        op.origin = j.at("origin").get<std::string>();
        break;
      case Kind::Ground:
        for (const auto& part : j.at("parts")) {
          op.parts.push_back({part.at("section").get<std::string>(), symbolsFrom(part.at("args"))});
        }
        break;
      case Kind::Assign:
        op.symbols = {parseSymbol(j.at("atom").get<std::string>(), "journal atom")};
        op.truth = parseTruthValue(j.at("value").get<std::string>());
        break;
      case Kind::Release:
        op.symbols = {parseSymbol(j.at("atom").get<std::string>(), "journal atom")};
        break;
      case Kind::Extend:
        op.id = j.at("id").get<QueryId>();
        op.text = j.at("rules").get<std::string>();
        op.origin = j.at("origin").get<std::string>();
        op.symbols = symbolsFrom(j.at("templates"));
        op.active = j.at("active").get<bool>();
        break;
      case Kind::SetActive:
        op.id = j.at("id").get<QueryId>();
        op.active = j.at("active").get<bool>();
        break;
      case Kind::RegisterFilter:
        op.id = j.at("id").get<QueryId>();
        op.symbols = symbolsFrom(j.at("templates"));
        break;
      case Kind::Unregister:
      case Kind::Lifetime:
        op.id = j.at("id").get<QueryId>();
        break;
      case Kind::Teach:
        op.section = j.at("section").get<std::string>();
        op.text = j.at("text").get<std::string>();
        op.origin = j.at("origin").get<std::string>();
        op.symbols = {parseSymbol(j.at("guard").get<std::string>(), "journal guard")};
        op.released = symbolsFrom(j.at("released"));
        op.note = j.at("note").get<std::string>();
        break;
      case Kind::Forget:
        op.symbols = {parseSymbol(j.at("guard").get<std::string>(), "journal guard")};
        op.note = j.at("note").get<std::string>();
        break;
    }
    if (op.kind == Kind::Extend || op.kind == Kind::RegisterFilter || op.kind == Kind::Lifetime) {
      const auto& solves = j.at("solves");
      if (!solves.is_null()) {
        op.lifetime = solves.get<std::uint64_t>();
      }
    }
    return op;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("malformed journal record: ") + e.what());
  }
}

}  // namespace knowteam::kb
