#pragma once

#include <clingo.hh>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace knowteam::kb {

// One answer set: its shown atoms as clingo symbols (never strings) and, for optimisation, its
// costs (one per priority level, highest priority first, as clingo reports them).
struct Model {
  std::vector<Clingo::Symbol> symbols;
  std::vector<std::int64_t> costs;
  bool optimal = false;      // clingo proved this model optimal (always true without optimisation)
  std::uint64_t number = 0;  // 1-based, in the order clingo found it
};

// A section with arguments for its parameters, as grounded: robot(leonardo) is {"robot",
// {leonardo}}.
struct ProgramPart {
  std::string section;
  std::vector<Clingo::Symbol> args;
};

struct SolveOptions {
  // Models to return; 0: all. For an optimisation problem only optimal models are returned
  // (clingo's --opt-mode=optN) unless `optimalOnly` is false.
  std::size_t models = 0;
  bool optimalOnly = true;
  // Solve under these assumptions (literals that must hold in the models), as clingo does.
  std::vector<std::pair<Clingo::Symbol, bool>> assumptions;
  // Stop searching after this long (the models found so far are kept; `interrupted` tells).
  std::optional<std::chrono::milliseconds> timeLimit;
};

struct SolveResult {
  std::vector<Model> models;
  bool satisfiable = false;
  bool exhausted = false;         // the search space was fully explored
  bool interrupted = false;       // stopped by SolveOptions::timeLimit
  std::uint64_t solveNumber = 0;  // how many solves this knowledge base has done, this included
};

}  // namespace knowteam::kb
