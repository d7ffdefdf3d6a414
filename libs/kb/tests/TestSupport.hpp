#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::kb::test {

inline Clingo::Symbol sym(const char* text) {
  return Clingo::parse_term(text);
}

inline std::vector<std::string> strings(const std::vector<Clingo::Symbol>& symbols) {
  std::vector<std::string> out;
  for (auto s : symbols) {
    out.push_back(s.to_string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Each model as its sorted atoms joined by spaces, the models sorted: what `kb solve` prints.
inline std::vector<std::string> answerSets(const SolveResult& result) {
  std::vector<std::string> out;
  for (const auto& m : result.models) {
    std::string line;
    for (const auto& a : strings(m.symbols)) {
      line += (line.empty() ? "" : " ") + a;
    }
    out.push_back(line);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace knowteam::kb::test
