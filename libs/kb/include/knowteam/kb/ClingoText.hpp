#pragma once

// Small helpers between clingo's text world and KnowTeam's: parsing symbols, splitting lists,
// and turning clingo's messages into errors that name the submitted text's line and column.
#include <clingo.hh>

#include <string>
#include <string_view>
#include <vector>

#include "knowteam/core/Error.hpp"

namespace knowteam::kb {

// Parses one ground term such as "p(a, -q(1))" or "-mobile(leonardo)". `what` names it in errors.
Clingo::Symbol parseSymbol(std::string_view text, std::string_view what);

// Splits "a(1, b) c; d" at blanks, commas and semicolons that are outside parentheses and quotes.
std::vector<std::string> splitTopLevel(std::string_view text);

// Collects clingo's messages during one call so that an exception can carry all of them.
class MessageLog {
 public:
  Clingo::Logger logger();
  void clear() { messages_.clear(); }
  const std::vector<std::string>& messages() const { return messages_; }
  // All messages, or `fallback` (the exception's text) when clingo sent none.
  std::string joined(std::string_view fallback) const;

 private:
  std::vector<std::string> messages_;
};

// clingo names text it was given "<string>" or "<block>"; this names it after its origin.
std::string renameOrigin(std::string message, std::string_view origin);

// An InputError carrying clingo's message, with line and column taken from its first
// "origin:line:column" position, and the section as the element.
InputError clingoInputError(std::string message, std::string_view origin, std::string_view section);

}  // namespace knowteam::kb
