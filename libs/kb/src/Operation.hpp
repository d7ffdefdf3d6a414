#pragma once

#include <clingo.hh>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/kb/Model.hpp"
#include "knowteam/kb/Query.hpp"

namespace knowteam::kb {

// One change to a knowledge base: what the journal records and what a rebuild replays.
struct Operation {
  enum class Kind {
    Configure,       // key, value
    Add,             // section, params, text, origin
    Ground,          // parts
    Assign,          // symbols[0] = atom, truth
    Release,         // symbols[0] = atom
    Extend,          // id, text = rules, origin, symbols = templates, lifetime
    SetActive,       // id, active
    RegisterFilter,  // id, symbols = templates, lifetime
    Unregister,      // id
    Lifetime,        // id, lifetime = solves left
    Teach,           // section, text, origin, symbols[0] = guard, released, note: a lesson
    Forget,          // symbols[0] = guard of a lesson taken back
  };

  Kind kind = Kind::Add;
  std::string section;
  std::vector<std::string> params;
  std::string text;
  std::string origin;
  std::vector<Clingo::Symbol> symbols;
  std::vector<ProgramPart> parts;
  Clingo::TruthValue truth = Clingo::TruthValue::False;
  std::string key;
  std::string value;
  QueryId id = 0;
  bool active = true;
  std::optional<std::uint64_t> lifetime;
  std::vector<Clingo::Symbol> released;  // Teach: earlier lessons it switched off for good
  std::string note;                      // Teach, Forget: the caller's, kept as it is
};

nlohmann::json toJson(const Operation& op);
// Throws knowteam::InputError naming what is missing or malformed.
Operation operationFromJson(const nlohmann::json& json);

const char* toString(Clingo::TruthValue value);
// "true", "false", "free"; throws InputError otherwise.
Clingo::TruthValue parseTruthValue(std::string_view text);

}  // namespace knowteam::kb
