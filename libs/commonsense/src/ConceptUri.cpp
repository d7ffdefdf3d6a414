#include "knowteam/commonsense/ConceptUri.hpp"

#include <vector>

namespace knowteam::commonsense {

namespace {

std::vector<std::string_view> splitPath(std::string_view path) {
  std::vector<std::string_view> parts;
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const auto slash = path.find('/', begin);
    const auto stop = slash == std::string_view::npos ? path.size() : slash;
    parts.push_back(path.substr(begin, stop - begin));
    if (slash == std::string_view::npos) {
      break;
    }
    begin = slash + 1;
  }
  return parts;
}

}  // namespace

std::optional<ConceptUri> ConceptUri::parse(std::string_view uri) {
  if (!uri.starts_with("/c/")) {
    return std::nullopt;
  }
  auto parts = splitPath(uri.substr(3));
  if (parts.size() < 2 || parts[0].empty() || parts[1].empty()) {
    return std::nullopt;
  }
  ConceptUri c;
  c.language = std::string(parts[0]);
  c.text = std::string(parts[1]);
  if (parts.size() > 2) {
    c.pos = std::string(parts[2]);
  }
  for (std::size_t i = 3; i < parts.size(); ++i) {
    c.sense += (i > 3 ? "/" : "") + std::string(parts[i]);
  }
  return c;
}

std::string ConceptUri::term() const {
  return "/c/" + language + "/" + text;
}

std::string ConceptUri::uri() const {
  std::string out = term();
  if (!pos.empty() || !sense.empty()) {
    out += "/" + pos;
  }
  if (!sense.empty()) {
    out += "/" + sense;
  }
  return out;
}

std::string conceptUri(std::string_view textOrUri, std::string_view language) {
  if (textOrUri.starts_with("/c/")) {
    return std::string(textOrUri);
  }
  std::string text;
  bool pendingSpace = false;
  for (const char ch : textOrUri) {
    if (ch == ' ' || ch == '\t' || ch == '_') {
      pendingSpace = !text.empty();
      continue;
    }
    if (pendingSpace) {
      text += '_';
      pendingSpace = false;
    }
    text += (ch >= 'A' && ch <= 'Z') ? static_cast<char>(ch - 'A' + 'a') : ch;
  }
  return "/c/" + std::string(language) + "/" + text;
}

std::string relationUri(std::string_view nameOrUri) {
  if (nameOrUri.starts_with("/r/")) {
    return std::string(nameOrUri);
  }
  return "/r/" + std::string(nameOrUri);
}

std::string relationName(std::string_view uri) {
  if (uri.starts_with("/r/")) {
    uri.remove_prefix(3);
  }
  if (uri.ends_with("/")) {
    uri.remove_suffix(1);
  }
  return std::string(uri);
}

std::string_view languageOf(std::string_view uri) {
  if (!uri.starts_with("/c/")) {
    return {};
  }
  uri.remove_prefix(3);
  return uri.substr(0, uri.find('/'));
}

std::string displayText(std::string_view uri) {
  const auto c = ConceptUri::parse(uri);
  std::string text = c ? c->text : std::string(uri);
  for (auto& ch : text) {
    if (ch == '_') {
      ch = ' ';
    }
  }
  return text;
}

}  // namespace knowteam::commonsense
