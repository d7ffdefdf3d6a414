// knowteam kb ...: the knowledge base from the command line.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "Commands.hpp"
#include "KbSession.hpp"
#include "KbShell.hpp"
#include "TextFile.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::cli {

namespace {

struct KbOptions {
  std::vector<std::string> files;
  std::size_t models = 0;
  std::vector<std::string> clingoArgs;
  std::string journal;
  std::string script;
};

kb::KnowledgeBaseOptions knowledgeBaseOptions(const KbOptions& options) {
  kb::KnowledgeBaseOptions out;
  out.clingoArgs = options.clingoArgs;
  out.journal = options.journal;
  out.log = Logger("knowteam", std::make_shared<StreamSink>(), LogLevel::Warn);
  return out;
}

// Grounds `base` of the files and prints each answer set as one line of sorted atoms, the lines
// sorted; only optimal models of an optimisation problem; UNSATISFIABLE when there is none.
void runSolve(const KbOptions& options) {
  kb::KnowledgeBase kb(knowledgeBaseOptions(options));
  for (const auto& file : options.files) {
    kb.add("base", {}, readTextFile(file), file);
  }
  kb.ground("base");
  kb::SolveOptions solve;
  solve.models = options.models;
  printAnswerSets(std::cout, kb.solve(solve));
}

// Runs a command file; the first failing command stops it with "FILE:LINE: message".
void runScript(const KbOptions& options) {
  std::ifstream in(options.script);
  if (!in) {
    throw InputError("cannot open the file", Location{options.script});
  }
  kb::KnowledgeBase kb(knowledgeBaseOptions(options));
  KbSession session(kb, std::cout, std::filesystem::path(options.script).parent_path());
  std::string line;
  std::size_t number = 0;
  std::size_t commandLine = 0;
  auto status = KbSession::Status::Ready;
  while (std::getline(in, line)) {
    ++number;
    if (status == KbSession::Status::Ready) {
      commandLine = number;
    }
    try {
      status = session.feed(line);
    } catch (const Error& e) {
      std::cout.flush();
      throw InputError(e.what(), Location{options.script, commandLine});
    }
    if (status == KbSession::Status::Quit) {
      return;
    }
  }
  if (status == KbSession::Status::NeedMore) {
    throw InputError("the text of this command is not terminated",
                     Location{options.script, commandLine});
  }
}

void runShell(const KbOptions& options) {
  kb::KnowledgeBase kb(knowledgeBaseOptions(options));
  KbSession session(kb, std::cout);
  KbShell shell;
  if (shell.interactive()) {
    std::cout << "knowteam kb shell: type help for the commands, quit to leave\n";
  }
  std::string line;
  while (shell.readLine(session.prompt(), line)) {
    try {
      if (session.feed(line) == KbSession::Status::Quit) {
        break;
      }
    } catch (const Error& e) {
      std::cout.flush();
      std::cerr << "error: " << e.what() << "\n";
    }
  }
}

}  // namespace

void addKbCommands(CLI::App& app) {
  auto* kb = app.add_subcommand(
      "kb", "The ASP knowledge base (clingo); without a subcommand an interactive shell");
  kb->require_subcommand(0, 1);
  auto options = std::make_shared<KbOptions>();
  const auto common = [options](CLI::App* command) {
    command->add_option("--clingo", options->clingoArgs,
                        "Option passed to clingo, e.g. --clingo=--configuration=handy");
    command->add_option("--journal", options->journal,
                        "Journal file: replayed on start, every change appended");
  };
  common(kb);

  auto* solve = kb->add_subcommand("solve", "Ground and solve ASP files, print the answer sets");
  solve->add_option("files", options->files, "ASP files (clingo syntax)")
      ->required()
      ->check(CLI::ExistingFile);
  solve->add_option("-n,--models", options->models, "Number of models to print (0: all)")
      ->capture_default_str();
  common(solve);
  solve->callback([options] { runSolve(*options); });

  auto* run = kb->add_subcommand("run",
                                 "Run a file of knowledge-base commands (see 'help' in "
                                 "the shell)");
  run->add_option("file", options->script, "Command file")->required()->check(CLI::ExistingFile);
  common(run);
  run->callback([options] { runScript(*options); });

  kb->callback([kb, options] {
    if (kb->get_subcommands().empty()) {
      runShell(*options);
    }
  });
}

}  // namespace knowteam::cli
