#pragma once

#include <clingo.hh>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "knowteam/core/Logger.hpp"

namespace knowteam::kb {

// One answer set: its atoms as clingo symbols (never strings) and, for optimisation, its costs.
struct Model {
  std::vector<Clingo::Symbol> symbols;
  std::vector<std::int64_t> costs;
  bool optimal = false;
  std::uint64_t number = 0;  // 1-based, in the order clingo found it
};

struct SolveResult {
  std::vector<Model> models;
  bool satisfiable = false;
  bool exhausted = false;  // the search space was fully explored
};

// A knowledge base on one clingo Control: program sections are added and grounded, then solved.
class KnowledgeBase {
 public:
  explicit KnowledgeBase(std::vector<std::string> clingoArgs = {}, Logger log = {});
  KnowledgeBase(const KnowledgeBase&) = delete;
  KnowledgeBase& operator=(const KnowledgeBase&) = delete;

  // Adds rules to a section. A syntax error throws knowteam::InputError with clingo's message
  // and location and leaves the knowledge base as it was. `origin` names the source in errors.
  void add(std::string_view section, const std::vector<std::string>& params,
           std::string_view program, std::string_view origin = "<program>");
  void ground(std::string_view section, const std::vector<Clingo::Symbol>& args = {});
  // maxModels 0: all models.
  SolveResult solve(std::size_t maxModels = 0);

 private:
  Logger log_;
  std::vector<std::string> messages_;  // clingo's messages since the last call
  Clingo::Control control_;
};

}  // namespace knowteam::kb
