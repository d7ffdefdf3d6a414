#include "TeacherClient.hpp"

namespace knowteam::test {

namespace {

using namespace std::chrono_literals;
using namespace dialogue;

Directory onlyThe(const Identity& agent) {
  Directory peers;
  peers.add(Peer{agent.id, agent.name, agent.keys.publicKey, PeerRole::Teammate});
  return peers;
}

}  // namespace

TeacherClient::TeacherClient(const Identity& teacher, const Identity& agent,
                             const std::string& inbox, const std::string& outbox)
    : agentId_(agent.id), me_(context_, teacher, onlyThe(agent), clock_) {
  me_.connectToInbox(inbox);
  me_.connect(outbox);
  me_.start();
}

TeacherClient::~TeacherClient() {
  me_.stop();
}

TeacherClient::Exchange TeacherClient::exchange(const SpeechAct& act, ChildProcess& agent,
                                                SteadyTime deadline) {
  // Short rounds of resendReliably, each as patient as the check on the process is frequent.
  constexpr auto kRound = 100ms;
  constexpr auto kResend = 20ms;
  while (std::chrono::steady_clock::now() < deadline) {
    if (!agent.running()) {
      return {std::nullopt, true};
    }
    try {
      return {me_.resendReliably(act, kRound, kResend), false};
    } catch (const DialogueTimeout&) {
      // No reply yet: look at the process, then send the same act again.
    }
  }
  return {std::nullopt, !agent.running()};
}

SpeechAct TeacherClient::request(Performative performative, Content content) {
  return me_.makeRequest(agentId_, performative, std::move(content));
}

}  // namespace knowteam::test
