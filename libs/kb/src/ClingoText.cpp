#include "knowteam/kb/ClingoText.hpp"

#include <cctype>
#include <optional>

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

namespace {

struct Position {
  std::size_t line = 0;
  std::size_t column = 0;
  std::size_t end = 0;  // just after "line:column[-range]: "
};

std::size_t digits(const std::string& text, std::size_t at) {
  std::size_t n = 0;
  while (at + n < text.size() && std::isdigit(static_cast<unsigned char>(text[at + n]))) {
    ++n;
  }
  return n;
}

// "12:5-9: " or "12:5-13:2: " or "12:5" at `at`; nullopt if the text there is none of them.
std::optional<Position> parsePosition(const std::string& text, std::size_t at) {
  Position p;
  const auto lineDigits = digits(text, at);
  if (lineDigits == 0 || at + lineDigits >= text.size() || text[at + lineDigits] != ':') {
    return std::nullopt;
  }
  const auto columnAt = at + lineDigits + 1;
  const auto columnDigits = digits(text, columnAt);
  if (columnDigits == 0) {
    return std::nullopt;
  }
  p.line = std::stoul(text.substr(at, lineDigits));
  p.column = std::stoul(text.substr(columnAt, columnDigits));
  auto end = columnAt + columnDigits;
  if (end < text.size() && text[end] == '-') {
    ++end;
    while (end < text.size() &&
           (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == ':')) {
      ++end;
    }
    if (end > 0 && text[end - 1] == ':') {
      --end;  // the colon before the message
    }
  }
  if (text.compare(end, 2, ": ") == 0) {
    end += 2;
  }
  p.end = end;
  return p;
}

}  // namespace

InputError clingoInputError(std::string message, std::string_view origin,
                            std::string_view section) {
  Location where;
  where.file = std::string(origin);
  where.element = "section " + std::string(section);
  // clingo's positions read "origin:line:column[-column]" or "origin:line:column-line:column".
  const std::string prefix = std::string(origin) + ":";
  for (auto at = message.find(prefix); at != std::string::npos; at = message.find(prefix, at + 1)) {
    if (const auto position = parsePosition(message, at + prefix.size())) {
      where.line = position->line;
      where.column = position->column;
      // The location leads the error's text already; drop clingo's copy at the very start.
      if (at == 0) {
        message.erase(0, position->end);
      }
      break;
    }
  }
  return InputError(std::move(message), where);
}

}  // namespace knowteam::kb
