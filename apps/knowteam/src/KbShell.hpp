#pragma once

#include <filesystem>
#include <string>

namespace knowteam::cli {

// Reads the lines of the `knowteam kb` shell: with line editing and a persistent history
// (libedit) on a terminal, plain lines from a pipe or file.
class KbShell {
 public:
  KbShell();
  ~KbShell();
  KbShell(const KbShell&) = delete;
  KbShell& operator=(const KbShell&) = delete;

  bool interactive() const { return interactive_; }
  // False at the end of the input.
  bool readLine(const char* prompt, std::string& line);

 private:
  bool interactive_ = false;
  std::filesystem::path historyFile_;
};

}  // namespace knowteam::cli
