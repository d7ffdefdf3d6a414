#pragma once

// The knowledge-base console an agent serves (`knowteam agent`; `knowteam studio --kb-connect`):
// commands of the `knowteam kb` language (KbSession) on the agent's own knowledge base, with a
// history and an undo that takes back what a command changed (docs/USER_GUIDE.md, "Console").
#include <clingo.hh>

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "KbSession.hpp"
#include "knowteam/dialogue/AccessPolicy.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::cli {

// Only the agent's teachers may use it; everyone else is refused with the reason. clingo cannot
// remove rules, so the console makes its changes revocable as it makes them:
//  - rules added by `add` get a guard external kt_console(Session, N, Params...) in every body
//    (dialogue::guardProgram); `ground` sets the guards of the rules it grounded true; undoing the
//    ground sets them false again, undoing the add releases them (permanently false);
//  - `external` remembers the truth value it replaced, and undo restores it (clingo's default,
//    false, for an external the console had not assigned);
//  - `register` and `extend` are undone by unregistering the query, `query ID on|off` by the
//    opposite;
//  - read-only commands (solve, filter, stats, ...) change nothing: undo drops them from the
//    history together with the change before them, then solves again.
// `release`, `unregister`, `config`, `compact` and `journal load` cannot be taken back: undo stops
// at them. `load` and `journal` are refused (they would name files on the agent's machine).
// A command that fails is taken back at once, so the knowledge base is as it was. The models it
// shows leave its guards out. Thread-safe.
class AgentConsole {
 public:
  AgentConsole(kb::KnowledgeBase& kb, std::string agentName, std::set<AgentId> teachers);
  ~AgentConsole();
  AgentConsole(const AgentConsole&) = delete;
  AgentConsole& operator=(const AgentConsole&) = delete;

  // The reply to a console request from `from`; a resent request gets the first reply again.
  dialogue::ConsoleReply handle(const dialogue::SpeechAct& request, const dialogue::Peer& from);
  static constexpr std::size_t kRememberedReplies = 256;

  // For a caller in the same process (tests).
  dialogue::ConsoleReply run(const std::string& command);
  dialogue::ConsoleReply undo();
  dialogue::ConsoleReply state();

  struct Recorder;  // the KbSessionObserver that writes down what a command changed

 private:
  struct Change;
  struct Entry {
    std::string command;
    std::vector<Change> changes;
  };
  struct Addition {
    Clingo::Symbol guard;  // with the section's parameters as constants
    std::string section;
    std::size_t params = 0;
    std::set<Clingo::Symbol> enabled;  // ground instances set true
    bool withdrawn = false;
  };

  dialogue::ConsoleReply describe(bool ok, std::string output, std::string error);
  std::string quietly(const std::string& command);
  void takeBack(std::vector<Change>& changes);

  kb::KnowledgeBase& kb_;
  std::string agentName_;
  std::set<AgentId> teachers_;
  std::string sessionKey_;  // in every guard, so guards of an earlier run never collide
  std::ostringstream out_;
  std::unique_ptr<Recorder> recorder_;
  KbSession session_;
  std::vector<Entry> history_;
  std::vector<Addition> additions_;
  std::map<Clingo::Symbol, Clingo::TruthValue> assigned_;
  std::string models_;
  std::map<std::pair<AgentId, std::uint64_t>, dialogue::ConsoleReply> replies_;
  std::deque<std::pair<AgentId, std::uint64_t>> replyOrder_;
  std::recursive_mutex mutex_;
};

}  // namespace knowteam::cli
