#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "knowteam/core/AgentId.hpp"

namespace knowteam::dialogue {

enum class Performative { Command, Query, Inform };
const char* toString(Performative p);

// Contents, one per kind of act (schemas/SpeechAct.capnp).
struct Program {  // Inform: teach rules and facts
  std::string text;
  bool exception = false;
};
struct FilterRequest {  // Query: template literals
  std::string templates;
};
struct ExtensionRequest {  // Query: temporary rules, then templates over their results
  std::string rules;
  std::string templates;
};
struct Task {  // Command
  std::string name;
  std::vector<std::pair<std::string, std::string>> parameters;
};
struct Answer {  // Inform answering a Query
  std::vector<std::string> inAll;
  std::vector<std::string> inSome;
  std::uint32_t models = 0;
};
struct Status {  // Inform acknowledging or refusing
  bool accepted = false;
  std::string reason;
};

// The knowledge-base console (Command / Inform): a teacher runs commands of the `knowteam kb`
// language on the agent's knowledge base and undoes them (apps/knowteam AgentConsole).
enum class ConsoleOp { Run, Undo, State };
struct ConsoleRequest {  // Command
  ConsoleOp op = ConsoleOp::State;
  std::string command;  // with Run
};
struct ConsoleReply {  // Inform answering a ConsoleRequest
  bool ok = false;     // false: refused, `error` says why, nothing changed
  std::string output;
  std::string error;
  std::vector<std::string> history;  // the console's commands in force, oldest first
  std::string statistics;
  std::string models;                // the latest solve's answer sets, one a line
  std::vector<std::string> queries;  // "ID: what registered it"
};

using Content = std::variant<Program, FilterRequest, ExtensionRequest, Task, Answer, Status,
                             ConsoleRequest, ConsoleReply>;

// A speech act (thesis §9.2): who says what to whom, and which earlier act it answers, so that
// many dialogues can run at once.
struct SpeechAct {
  std::uint64_t id = 0;
  std::uint64_t answers = 0;  // 0: opens a dialogue
  AgentId sender;
  std::vector<AgentId> receivers;
  Performative performative = Performative::Inform;
  std::int64_t timeNs = 0;  // sender's wall clock, ns since the Unix epoch
  Content content;
};

// Now on the wall clock, ns since the Unix epoch: what SpeechAct::timeNs holds.
std::int64_t wallClockNs();
// A source of wall-clock time like wallClockNs, so that tests can set the time.
using WallClock = std::function<std::int64_t()>;

// Cap'n Proto bytes of a speech act, and back. decode() throws InputError for bytes that are no
// speech act, or whose performative does not fit its content.
std::vector<std::byte> encode(const SpeechAct& act);
SpeechAct decode(std::span<const std::byte> bytes);

// Checks that performative and content fit: Inform carries Program, Answer, Status or
// ConsoleReply; Query a filter or an extension; Command a Task or ConsoleRequest. Throws InputError
// otherwise.
void checkShape(const SpeechAct& act);

}  // namespace knowteam::dialogue
