#include "AspVariables.hpp"

#include <algorithm>
#include <cctype>

#include "knowteam/solvers/asp/AspText.hpp"

namespace knowteam::solvers::asp {

namespace {

bool isNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '\'';
}

bool startsName(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// Walks `text`, handing each variable token to `onVariable` and everything else to `onOther`.
template <typename Variable, typename Other>
void scan(std::string_view text, Variable onVariable, Other onOther) {
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '"') {  // a string, with backslash escapes
      std::size_t j = i + 1;
      while (j < text.size() && text[j] != '"') {
        j += text[j] == '\\' ? 2 : 1;
      }
      j = std::min(j + 1, text.size());
      onOther(text.substr(i, j - i));
      i = j;
    } else if (c == '%') {  // a comment: %* block *% or to the end of the line
      std::size_t end;
      if (i + 1 < text.size() && text[i + 1] == '*') {
        const auto close = text.find("*%", i + 2);
        end = close == std::string_view::npos ? text.size() : close + 2;
      } else {
        const auto newline = text.find('\n', i);
        end = newline == std::string_view::npos ? text.size() : newline;
      }
      onOther(" ");
      i = end;
    } else if (c == '#' || std::isdigit(static_cast<unsigned char>(c)) != 0) {
      // a directive (#count) or a number: copied with the name characters that follow
      std::size_t j = i + 1;
      while (j < text.size() && isNameChar(text[j])) {
        ++j;
      }
      onOther(text.substr(i, j - i));
      i = j;
    } else if (startsName(c)) {
      std::size_t j = i;
      while (j < text.size() && isNameChar(text[j])) {
        ++j;
      }
      const auto token = text.substr(i, j - i);
      if (isAspVariable(token)) {
        onVariable(token);
      } else {
        onOther(token);
      }
      i = j;
    } else {
      onOther(text.substr(i, 1));
      ++i;
    }
  }
}

}  // namespace

std::string renameVariables(std::string_view text,
                            const std::function<std::string(std::string_view)>& rename) {
  std::string out;
  out.reserve(text.size() + 16);
  scan(
      text, [&](std::string_view v) { out += rename(v); }, [&](std::string_view o) { out += o; });
  return out;
}

std::vector<std::string> variablesOf(std::string_view text) {
  std::vector<std::string> out;
  scan(
      text,
      [&](std::string_view v) {
        if (std::find(out.begin(), out.end(), v) == out.end()) {
          out.emplace_back(v);
        }
      },
      [](std::string_view) {});
  return out;
}

std::vector<std::string> splitOutside(std::string_view text, char separator) {
  std::vector<std::string> out;
  std::string current;
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      current += c;
      if (c == '\\' && i + 1 < text.size()) {
        current += text[++i];
      } else if (c == '"') {
        inString = false;
      }
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == '(' || c == '{' || c == '[') {
      ++depth;
    } else if (c == ')' || c == '}' || c == ']') {
      --depth;
    } else if (c == separator && depth == 0) {
      out.push_back(std::move(current));
      current.clear();
      continue;
    }
    current += c;
  }
  out.push_back(std::move(current));
  return out;
}

}  // namespace knowteam::solvers::asp
