#pragma once

#include <optional>
#include <string>

#include "ChildProcess.hpp"
#include "knowteam/core/SystemClock.hpp"
#include "knowteam/dialogue/DialogueAgent.hpp"
#include "knowteam/net/Context.hpp"

namespace knowteam::test {

// The teacher at a running `knowteam agent`: an in-process DialogueAgent with the teacher's
// identity, connected to the agent's inbox and outbox. It sends acts made once, again until
// their reply comes, and learns that the agent died from its process, not from a long timeout.
class TeacherClient {
 public:
  TeacherClient(const dialogue::Identity& teacher, const dialogue::Identity& agent,
                const std::string& inbox, const std::string& outbox);
  ~TeacherClient();
  TeacherClient(const TeacherClient&) = delete;
  TeacherClient& operator=(const TeacherClient&) = delete;

  struct Exchange {
    std::optional<dialogue::SpeechAct> reply;  // none: the agent died first, or the deadline
    bool agentDied = false;
  };
  // Sends `act` (and again every 20 ms) until its reply arrives, the agent's process has ended
  // (looked at every 100 ms), or the deadline.
  Exchange exchange(const dialogue::SpeechAct& act, ChildProcess& agent, SteadyTime deadline);
  // A new request to the agent (a fresh id).
  dialogue::SpeechAct request(dialogue::Performative performative, dialogue::Content content);

 private:
  AgentId agentId_;
  net::Context context_;
  SystemClock clock_;
  dialogue::DialogueAgent me_;
};

}  // namespace knowteam::test
