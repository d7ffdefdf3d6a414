#pragma once

// The small command language of `knowteam kb` (shell) and `knowteam kb run FILE` (batch); the
// commands are listed in docs/USER_GUIDE.md and by `help`.
#include <filesystem>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::cli {

// Each answer set as one line, its atoms sorted and separated by one space; the lines sorted.
std::vector<std::string> answerSetLines(const kb::SolveResult& result);
// The lines, or "UNSATISFIABLE" when there is no answer set.
void printAnswerSets(std::ostream& out, const kb::SolveResult& result);

// What a session changes in its knowledge base, for a caller that can take it back (the agent's
// console, AgentConsole.hpp). Every hook but adding() is called after the change succeeded.
class KbSessionObserver {
 public:
  virtual ~KbSessionObserver() = default;
  // The rules of `add`/`load`, before they are added; may rewrite them (put them behind a guard).
  virtual std::string adding(const std::string& section, const std::vector<std::string>& params,
                             std::string rules) {
    (void)section;
    (void)params;
    return rules;
  }
  virtual void grounded(const std::vector<kb::ProgramPart>& parts) { (void)parts; }
  virtual void assigned(Clingo::Symbol atom, Clingo::TruthValue value) {
    (void)atom;
    (void)value;
  }
  virtual void queryAdded(kb::QueryId id) { (void)id; }
  virtual void queryActive(kb::QueryId id, bool active) {
    (void)id;
    (void)active;
  }
  // A change that cannot be taken back: release, unregister, config, compact, journal load.
  virtual void irreversible(const std::string& command) { (void)command; }
  // Whether `load` and `journal` may name files (not for a remote console: they are the agent's).
  virtual bool filesAllowed() const { return true; }
};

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
  // Feeds every line of `text` (one command or several, `CMD <<END ... END` included). Throws
  // knowteam::Error for a bad command (the commands before it have run) or for a text that ends
  // inside a command's text (then nothing of that command ran).
  void run(const std::string& text);
  // Reports every change to `observer` (nullptr: none); it must outlive the session.
  void observe(KbSessionObserver* observer) { observer_ = observer; }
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
  KbSessionObserver* observer_ = nullptr;
  std::map<kb::QueryId, std::string> queryOrigins_;  // the commands that registered queries
};

}  // namespace knowteam::cli
