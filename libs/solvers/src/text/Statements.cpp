#include "Statements.hpp"

#include <cctype>

namespace knowteam::solvers::text {

std::vector<Statement> splitStatements(std::string_view whole) {
  std::vector<Statement> out;
  std::size_t start = 0;
  while (start <= whole.size()) {
    const std::size_t end = std::min(whole.find(';', start), whole.size());
    const std::string_view piece = whole.substr(start, end - start);
    if (!trim(piece).empty()) {
      out.push_back({piece, start});
    }
    start = end + 1;
  }
  return out;
}

std::string masked(std::string_view whole, std::size_t offset, std::size_t length) {
  std::string out(whole.substr(0, offset + length));
  for (std::size_t i = 0; i < offset; ++i) {
    if (out[i] != '\n') {
      out[i] = ' ';
    }
  }
  return out;
}

Location locate(std::string_view whole, std::size_t offset, const std::string& origin) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < whole.size(); ++i) {
    if (whole[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return Location(origin, line, column);
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) {
    text.remove_prefix(1);
  }
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) {
    text.remove_suffix(1);
  }
  return text;
}

bool isIdentifier(std::string_view text) {
  if (text.empty() ||
      !(std::isalpha(static_cast<unsigned char>(text.front())) || text.front() == '_')) {
    return false;
  }
  for (const char c : text) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') {
      return false;
    }
  }
  return true;
}

}  // namespace knowteam::solvers::text
