#include "KbShell.hpp"

#include <cstdlib>
#include <editline/readline.h>
#include <iostream>
#include <memory>
#include <unistd.h>

namespace knowteam::cli {

namespace {
constexpr int kHistoryLength = 1000;
}

KbShell::KbShell() : interactive_(::isatty(STDIN_FILENO) != 0) {
  if (!interactive_) {
    return;
  }
  if (const char* home = std::getenv("HOME")) {
    historyFile_ = std::filesystem::path(home) / ".knowteam_kb_history";
  }
  using_history();
  stifle_history(kHistoryLength);
  if (!historyFile_.empty()) {
    read_history(historyFile_.c_str());
  }
}

KbShell::~KbShell() {
  if (interactive_ && !historyFile_.empty()) {
    write_history(historyFile_.c_str());
  }
}

bool KbShell::readLine(const char* prompt, std::string& line) {
  if (!interactive_) {
    return static_cast<bool>(std::getline(std::cin, line));
  }
  std::unique_ptr<char, decltype(&std::free)> input(readline(prompt), &std::free);
  if (!input) {
    std::cout << "\n";
    return false;
  }
  line = input.get();
  if (!line.empty()) {
    add_history(input.get());
  }
  return true;
}

}  // namespace knowteam::cli
