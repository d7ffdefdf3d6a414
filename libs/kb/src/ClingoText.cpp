#include "ClingoText.hpp"

#include <regex>

namespace knowteam::kb {

Clingo::Symbol parseSymbol(std::string_view text, std::string_view what) {
  MessageLog log;
  std::string copy(text);
  try {
    return Clingo::parse_term(copy.c_str(), log.logger());
  } catch (const std::exception& e) {
    throw InputError(std::string(what) + " '" + copy +
                     "' is not a ground term: " + renameOrigin(log.joined(e.what()), what));
  }
}

std::vector<std::string> splitTopLevel(std::string_view text) {
  std::vector<std::string> out;
  std::string current;
  int depth = 0;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      current += c;
      if (c == '\\' && i + 1 < text.size()) {
        current += text[++i];
      } else if (c == '"') {
        quoted = false;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
    } else if (c == '(') {
      ++depth;
    } else if (c == ')') {
      --depth;
    }
    const bool separator =
        depth == 0 && (c == ' ' || c == '\t' || c == '\n' || c == ',' || c == ';');
    if (separator) {
      if (!current.empty()) {
        out.push_back(std::move(current));
        current.clear();
      }
    } else {
      current += c;
    }
  }
  if (!current.empty()) {
    out.push_back(std::move(current));
  }
  return out;
}

Clingo::Logger MessageLog::logger() {
  return [this](Clingo::WarningCode, char const* message) { messages_.emplace_back(message); };
}

std::string MessageLog::joined(std::string_view fallback) const {
  if (messages_.empty()) {
    return std::string(fallback);
  }
  std::string out;
  for (const auto& m : messages_) {
    std::string trimmed = m;
    while (!trimmed.empty() && trimmed.back() == '\n') {
      trimmed.pop_back();
    }
    out += (out.empty() ? "" : "\n") + trimmed;
  }
  return out;
}

std::string renameOrigin(std::string message, std::string_view origin) {
  for (const std::string_view name : {"<string>", "<block>"}) {
    for (auto pos = message.find(name); pos != std::string::npos;
         pos = message.find(name, pos + origin.size())) {
      message.replace(pos, name.size(), origin);
    }
  }
  return message;
}

InputError clingoInputError(std::string message, std::string_view origin,
                            std::string_view section) {
  Location where;
  where.file = std::string(origin);
  where.element = "section " + std::string(section);
  // clingo's positions read "origin:line:column[-column]" or "origin:line:column-line:column".
  std::string pattern;
  for (char c : origin) {
    if (std::string_view("\\^$.|?*+()[]{}").find(c) != std::string_view::npos) {
      pattern += '\\';
    }
    pattern += c;
  }
  std::smatch match;
  if (std::regex_search(message, match, std::regex(pattern + ":([0-9]+):([0-9]+)"))) {
    where.line = std::stoul(match[1].str());
    where.column = std::stoul(match[2].str());
  }
  // The location leads the error's text already; drop clingo's copy of it at the very start.
  if (std::regex_search(message, match,
                        std::regex("^" + pattern + ":[0-9]+:[0-9]+(-[0-9:]+)?: "))) {
    message = message.substr(static_cast<std::size_t>(match.length(0)));
  }
  return InputError(std::move(message), where);
}

}  // namespace knowteam::kb
