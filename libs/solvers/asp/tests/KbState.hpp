#pragma once

// What a test compares to see that a knowledge base is unchanged: its program's counters and the
// models of a fresh solve (timings left out).
#include <algorithm>
#include <string>
#include <vector>

#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::solvers::asp::testing {

struct KbState {
  std::uint64_t atoms = 0;
  std::uint64_t externals = 0;
  std::uint64_t sections = 0;
  std::uint64_t extensionQueries = 0;
  std::uint64_t filterQueries = 0;
  std::vector<std::vector<std::string>> models;

  friend bool operator==(const KbState&, const KbState&) = default;
};

inline std::vector<std::vector<std::string>> modelsOf(const kb::SolveResult& result) {
  std::vector<std::vector<std::string>> out;
  for (const auto& m : result.models) {
    std::vector<std::string> atoms;
    for (auto s : m.symbols) {
      atoms.push_back(s.to_string());
    }
    std::sort(atoms.begin(), atoms.end());
    out.push_back(std::move(atoms));
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Counters without solving, and the models of the latest solve.
inline KbState stateOf(const kb::KnowledgeBase& kb) {
  const auto s = kb.statistics();
  KbState out{s.atoms, s.externals, s.sections, s.extensionQueries, s.filterQueries, {}};
  if (const auto snapshot = kb.snapshot()) {
    out.models = modelsOf(snapshot->result());
  }
  return out;
}

}  // namespace knowteam::solvers::asp::testing
