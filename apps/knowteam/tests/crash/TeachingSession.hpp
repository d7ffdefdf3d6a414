#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "knowteam/dialogue/SpeechAct.hpp"

namespace knowteam::test {

// One act of the scripted teaching session, made once and sent as it is (the same id and time)
// before and after any crash.
struct SessionAct {
  std::string name;  // "I1", ... for reports
  dialogue::SpeechAct act;
  // Atoms in every model once this Inform was taught, whatever the session does after it (what
  // an acknowledged Inform is seen by after a restart).
  std::vector<std::string> shows;
  bool isInform() const { return act.performative == dialogue::Performative::Inform; }
  bool isCommand() const { return act.performative == dialogue::Performative::Command; }
};

// The knowledge base the agent starts with (its `programs`).
inline constexpr const char* kBaseProgram = "cup(c1). cup(c2).\n";
// What the check queries ask for: every predicate the session teaches.
inline constexpr const char* kEverythingTaught =
    "cup(wildcard) graspable(wildcard) broken(wildcard) location(wildcard, wildcard) "
    "heavy(wildcard)";
// The task the session's Command queues, as `knowteam agent` prints it: "task N from alice: ...".
inline constexpr const char* kSessionTask = "bring colour=red to=office";

// A teacher's session with fixed act ids: a rule, a fact, a constraint, an Inform refused as
// inconsistent, a fact an exception overrides later, a Query, the exception, a Command, and a
// fact that takes back what a rule derived.
std::vector<SessionAct> teachingSession(AgentId teacher, AgentId agent, std::int64_t timeNs);

// The replies of a crash-free session, in order (what the test expects of it).
std::vector<std::string> expectedReplies(AgentId teacher);
// The atoms the session leaves in every model (sorted).
std::vector<std::string> expectedKnowledge();

// A reply's content as text, for comparing and reporting: "accepted: taught",
// "answer: 1 model; in all: a b; in some: a b".
std::string textOf(const dialogue::Content& content);

}  // namespace knowteam::test
