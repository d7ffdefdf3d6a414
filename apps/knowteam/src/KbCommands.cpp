// knowteam kb ...: the knowledge base from the command line.
#include <fstream>
#include <iostream>
#include <sstream>

#include "Commands.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::cli {

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError("cannot open the file", Location{path});
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct SolveOptions {
  std::vector<std::string> files;
  std::size_t models = 1;
  std::vector<std::string> clingoArgs;
};

void runSolve(const SolveOptions& options) {
  std::vector<std::string> args = options.clingoArgs;
  kb::KnowledgeBase kb(args, Logger("knowteam", std::make_shared<StreamSink>()));
  for (const auto& file : options.files) {
    kb.add("base", {}, readFile(file), file);
  }
  kb.ground("base");
  const auto result = kb.solve(options.models);
  for (const auto& model : result.models) {
    std::cout << "Answer: " << model.number << "\n";
    std::string line;
    for (const auto& symbol : model.symbols) {
      line += (line.empty() ? "" : " ") + symbol.to_string();
    }
    std::cout << line << "\n";
    if (!model.costs.empty()) {
      std::cout << "Optimization:";
      for (auto c : model.costs) {
        std::cout << " " << c;
      }
      std::cout << (model.optimal ? " (optimal)" : "") << "\n";
    }
  }
  std::cout << (result.satisfiable ? "SATISFIABLE" : "UNSATISFIABLE") << "\n";
  std::cout << "Models: " << result.models.size()
            << (result.exhausted || !result.satisfiable ? "" : "+") << "\n";
}

}  // namespace

void addKbCommands(CLI::App& app) {
  auto* kb = app.add_subcommand("kb", "The ASP knowledge base (clingo)");
  kb->require_subcommand(1);

  auto options = std::make_shared<SolveOptions>();
  auto* solve = kb->add_subcommand("solve", "Ground and solve ASP files, print the answer sets");
  solve->add_option("files", options->files, "ASP files (clingo syntax)")
      ->required()
      ->check(CLI::ExistingFile);
  solve->add_option("-n,--models", options->models, "Number of models to print (0: all)")
      ->capture_default_str();
  solve->add_option("--clingo", options->clingoArgs,
                    "Option passed to clingo, e.g. --clingo=--opt-mode=optN");
  solve->callback([options] { runSolve(*options); });
}

}  // namespace knowteam::cli
