// The agent's speech-act channel: task queue, dialogue manager, sealed acts over libs/net.
#include "AgentParts.hpp"

namespace knowteam::agent {

void AgentParts::openSpeech() {
  if (!config.dialogue) {
    return;
  }
  const DialogueConfig& d = *config.dialogue;
  tasks = d.taskLog.empty() ? std::make_unique<dialogue::TaskQueue>()
                            : std::make_unique<dialogue::TaskQueue>(d.taskLog);
  if (tasks->damage()) {
    log.warn("task log damaged: {}", *tasks->damage());
  }
  manager = std::make_unique<dialogue::DialogueManager>(
      config.identity.id, *knowledge, d.policy, *tasks, *clock, d.budgets, log.child("dialogue"));
  dialogue::DialogueAgentOptions options;
  options.teamKey = config.teamKey;
  options.admission = d.admission;
  speech = std::make_unique<dialogue::DialogueAgent>(*net, config.identity, d.peers, *clock,
                                                     manager.get(), options, log.child("dialogue"));
}

void AgentParts::openSpeechSockets() {
  if (speech) {
    const DialogueConfig& d = *config.dialogue;
    bound.push_back(speech->bindInbox(d.inbox));
    bound.push_back(speech->bind(d.outbox));
    for (const auto& a : d.connect) {
      speech->connect(a);
    }
    for (const auto& a : d.connectInbox) {
      speech->connectToInbox(a);
    }
    speech->start();
  }
}

}  // namespace knowteam::agent
