#pragma once

// Terminal output of `knowteam cn`: a progress bar for imports, edge and finding listings.
#include <CLI/CLI.hpp>

#include <chrono>
#include <ostream>
#include <string>
#include <vector>

#include "knowteam/commonsense/DumpImporter.hpp"
#include "knowteam/commonsense/SearchPath.hpp"

namespace knowteam::cli {

// "[#########           ]  45%  1,234,567 lines  210,000 lines/s" on stderr, redrawn in place
// at most 10 times a second; silent when disabled (not a terminal, or --quiet).
class ProgressBar {
 public:
  ProgressBar(std::string label, bool enabled);
  void update(const commonsense::ImportProgress& progress);
  void finish();

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point lastDraw_{};
};

void printEdges(std::ostream& out, const std::vector<commonsense::Edge>& edges);
void printFindings(std::ostream& out, const std::vector<commonsense::Finding>& findings,
                   std::size_t pathsEach);

// `knowteam cn asp`, in CnAspCommand.cpp.
void addCnAspCommand(CLI::App& cn);

}  // namespace knowteam::cli
