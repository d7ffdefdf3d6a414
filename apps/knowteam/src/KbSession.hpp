#pragma once

// The small command language of `knowteam kb` (shell) and `knowteam kb run FILE` (batch); the
// commands are listed in docs/USER_GUIDE.md and by `help`.
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::cli {

// Each answer set as one line, its atoms sorted and separated by one space; the lines sorted.
std::vector<std::string> answerSetLines(const kb::SolveResult& result);
// The lines, or "UNSATISFIABLE" when there is no answer set.
void printAnswerSets(std::ostream& out, const kb::SolveResult& result);

class KbSession {
 public:
  enum class Status { Ready, NeedMore, Quit };

  // Relative file names of `load` are taken from `directory` (a script's own directory).
  KbSession(kb::KnowledgeBase& kb, std::ostream& out, std::filesystem::path directory = {})
      : kb_(kb), out_(out), directory_(std::move(directory)) {}

  // Feeds one input line. A command ending in `<<WORD` takes the following lines up to a line
  // `WORD` as its text (NeedMore until then). Throws knowteam::Error for a bad command; the
  // knowledge base is then unchanged.
  Status feed(const std::string& line);
  const char* prompt() const { return pending_.empty() ? "kb> " : "... "; }
  static std::string help();

 private:
  void execute(const std::string& command, const std::string& text);
  void solve(const std::vector<std::string>& words);
  void filter(const std::string& templates) const;
  void extend(const std::vector<std::string>& words, const std::string& rules);
  void printUpdate(const kb::QueryUpdate& update);

  kb::KnowledgeBase& kb_;
  std::ostream& out_;
  std::filesystem::path directory_;
  std::string pending_;     // the command waiting for its text
  std::string terminator_;  // the line that ends the text
  std::string text_;
};

}  // namespace knowteam::cli
