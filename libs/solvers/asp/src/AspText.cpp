#include "knowteam/solvers/asp/AspText.hpp"

#include <cctype>

namespace knowteam::solvers::asp {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())) != 0) {
    s.remove_prefix(1);
  }
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) {
    s.remove_suffix(1);
  }
  return s;
}

}  // namespace

AspText AspText::parse(std::string_view conditionString) {
  AspText out;
  std::string body;
  std::size_t start = 0;
  while (start <= conditionString.size()) {
    auto end = conditionString.find('\n', start);
    if (end == std::string_view::npos) {
      end = conditionString.size();
    }
    const auto line = trim(conditionString.substr(start, end - start));
    if (line.starts_with("#minimize") || line.starts_with("#maximize")) {
      out.optimisation.emplace_back(line);
    } else if (!line.empty()) {
      if (!body.empty()) {
        body += '\n';
      }
      body += line;
    }
    start = end + 1;
  }
  auto trimmed = trim(body);
  if (trimmed.ends_with('.')) {
    trimmed.remove_suffix(1);
  }
  out.body = std::string(trim(trimmed));
  return out;
}

bool isAspVariable(std::string_view name) {
  std::size_t i = 0;
  while (i < name.size() && name[i] == '_') {
    ++i;
  }
  if (i == name.size() || std::isupper(static_cast<unsigned char>(name[i])) == 0) {
    return false;
  }
  for (; i < name.size(); ++i) {
    const char c = name[i];
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_' && c != '\'') {
      return false;
    }
  }
  return true;
}

}  // namespace knowteam::solvers::asp
