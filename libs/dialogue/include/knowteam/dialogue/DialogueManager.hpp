#pragma once

#include <clingo.hh>

#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "knowteam/core/Clock.hpp"
#include "knowteam/core/Logger.hpp"
#include "knowteam/dialogue/AccessPolicy.hpp"
#include "knowteam/dialogue/Identity.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"
#include "knowteam/dialogue/TaskQueue.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::dialogue {

// What one request may cost the knowledge base (kb::Budget): over it, the request is refused
// with the reason, and the knowledge base is as it was.
struct DialogueManagerOptions {
  kb::Budget inform{200'000, std::chrono::milliseconds(2000), std::chrono::milliseconds(2000)};
  kb::Budget query{200'000, std::chrono::milliseconds(2000), std::chrono::milliseconds(2000)};
};

// Answers the speech acts an agent receives (thesis §9.2, Figure 9.2):
//  - Inform with rules: checked against the access policy over the whole text, taught to the
//    knowledge base as a lesson (kb::Lesson: part of the live program, whose models are those of
//    grounding all of it in one step, whatever the order of teaching), kept only if the knowledge
//    base stays consistent, and journaled as one record with its reply. An Inform marked as
//    exception may override earlier taught knowledge (a teacher's any, anyone else's only their
//    own): the newest conflicting Informs are switched off until the knowledge base is
//    consistent again. Answered with an accepting Status, or a refusing one carrying clingo's
//    message or the reason; a refused Inform leaves the models exactly as they were.
//  - Query (filter or extension query): answered with an Inform of the matches.
//  - Command: put into the task queue and acknowledged.
// Thread-safe; requests are handled one at a time.
class DialogueManager {
 public:
  DialogueManager(AgentId self, kb::KnowledgeBase& kb, AccessPolicy policy, TaskQueue& tasks,
                  const Clock& clock, Logger log = {});
  DialogueManager(AgentId self, kb::KnowledgeBase& kb, AccessPolicy policy, TaskQueue& tasks,
                  const Clock& clock, DialogueManagerOptions options, Logger log = {});

  // The reply to a request from `from` (whose identity the transport has proven). A request that
  // arrives again (a sender resending until it hears back) gets the same reply and is not carried
  // out twice: an Inform's reply is kept with it in the journal; of the others the last
  // kRememberedReplies are kept here (DialogueAgent's act log keeps every reply persistently).
  SpeechAct handle(const SpeechAct& request, const Peer& from);
  static constexpr std::size_t kRememberedReplies = 1024;

  // Guards of the Informs taught so far and still in force, oldest first.
  std::vector<Clingo::Symbol> taught() const;

 private:
  Status inform(const Program& program, const SpeechAct& request, const Peer& from);
  Content query(const SpeechAct& request, const Peer& from);
  Status command(const Task& task, const SpeechAct& request, const Peer& from);

  AgentId self_;
  kb::KnowledgeBase& kb_;
  AccessPolicy policy_;
  TaskQueue& tasks_;
  const Clock& clock_;
  DialogueManagerOptions options_;
  Logger log_;
  mutable std::mutex mutex_;
  std::vector<Clingo::Symbol> taught_;  // guards in force, in teaching order
  // The reply to every Inform taught, by "<sender>-<act id>": kept in the journal with the
  // lesson, so a resent Inform is answered the same way after a restart too.
  std::map<std::string, Status> replies_;
  std::map<std::pair<AgentId, std::uint64_t>, SpeechAct> requestReplies_;  // by (sender, id)
  std::deque<std::pair<AgentId, std::uint64_t>> replyOrder_;               // oldest first
  std::uint64_t nextReplyId_ = 1;
  std::uint64_t nextSequence_ = 1;  // of the next Inform's guard
};

// The guard external of an Inform: informed(<sequence>, "<sender>-<act id>"). The sequence number
// orders Informs by teaching time, also after a restart (the guards in force are read back from
// the models); the key makes it unique and lets a resent Inform be recognised.
Clingo::Symbol informGuard(std::uint64_t sequence, AgentId sender, std::uint64_t actId);

}  // namespace knowteam::dialogue
