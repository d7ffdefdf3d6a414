#include "knowteam/dialogue/DialogueManager.hpp"

#include <algorithm>
#include <chrono>
#include <random>

#include "knowteam/core/Error.hpp"
#include "knowteam/dialogue/GuardedProgram.hpp"
#include "knowteam/kb/FilterQuery.hpp"

namespace knowteam::dialogue {

namespace {

std::vector<std::string> texts(const std::vector<Clingo::Symbol>& symbols) {
  std::vector<std::string> out;
  out.reserve(symbols.size());
  for (auto s : symbols) {
    out.push_back(s.to_string());
  }
  return out;
}

Answer toAnswer(const kb::FilterAnswer& answer) {
  return Answer{texts(answer.inAll), texts(answer.inSome),
                static_cast<std::uint32_t>(answer.perModel.size())};
}

std::string sectionOf(AgentId sender, std::uint64_t actId) {
  return "inform_" + sender.toString() + "_" + std::to_string(actId);
}

}  // namespace

Clingo::Symbol informGuard(std::uint64_t sequence, AgentId sender, std::uint64_t actId) {
  const std::string key = sender.toString() + "-" + std::to_string(actId);
  return Clingo::Function(
      "informed", {Clingo::Number(static_cast<int>(sequence)), Clingo::String(key.c_str())});
}

DialogueManager::DialogueManager(AgentId self, kb::KnowledgeBase& kb, AccessPolicy policy,
                                 TaskQueue& tasks, const Clock& clock, Logger log)
    : self_(self),
      kb_(kb),
      policy_(std::move(policy)),
      tasks_(tasks),
      clock_(clock),
      log_(std::move(log)),
      nextReplyId_(std::random_device{}() | 1ULL) {
  // After a restart the knowledge base's journal has brought the taught sections back; their
  // guards that are true tell which Informs are still in force.
  kb_.solve(kb::SolveOptions{1, false, {}});
  const auto inForce =
      kb_.filter(kb::FilterQuery({Clingo::Function("informed", {kb::wildcard(), kb::wildcard()})}));
  taught_ = inForce.inAll;  // sorted: by sequence number, which is teaching order
  for (auto guard : taught_) {
    nextSequence_ = std::max<std::uint64_t>(
        nextSequence_, static_cast<std::uint64_t>(guard.arguments()[0].number()) + 1);
  }
}

std::vector<Clingo::Symbol> DialogueManager::taught() const {
  std::lock_guard lock(mutex_);
  return taught_;
}

SpeechAct DialogueManager::handle(const SpeechAct& request, const Peer& from) {
  std::lock_guard lock(mutex_);
  const auto key = std::make_pair(from.id, request.id);
  if (auto it = replies_.find(key); it != replies_.end()) {
    return it->second;
  }
  SpeechAct reply;
  reply.id = nextReplyId_++;
  reply.answers = request.id;
  reply.sender = self_;
  reply.receivers = {from.id};
  reply.performative = Performative::Inform;
  reply.timeNs = wallClockNs();
  try {
    checkShape(request);
    if (request.answers != 0) {
      reply.content =
          Status{false, "act " + std::to_string(request.id) + " answers act " +
                            std::to_string(request.answers) + ", which is no open dialogue"};
    } else if (const auto* program = std::get_if<Program>(&request.content)) {
      reply.content = inform(*program, request, from);
    } else if (const auto* task = std::get_if<Task>(&request.content)) {
      reply.content = command(*task, request, from);
    } else if (request.performative == Performative::Query) {
      reply.content = query(request, from);
    } else {
      reply.content = Status{false, "an Inform that answers nothing must carry rules"};
    }
  } catch (const Error& e) {
    reply.content = Status{false, e.what()};
  }
  replies_.emplace(key, reply);
  replyOrder_.push_back(key);
  if (replyOrder_.size() > kRememberedReplies) {
    replies_.erase(replyOrder_.front());
    replyOrder_.pop_front();
  }
  const auto* status = std::get_if<Status>(&reply.content);
  log_.info("{} {} from {}: {}", toString(request.performative), request.id, from.name,
            status ? (status->accepted ? "accepted" : "refused: " + status->reason)
                   : std::string("answered"));
  return reply;
}

bool DialogueManager::consistent() {
  return kb_.solve(kb::SolveOptions{1, false, {}}).satisfiable;
}

Status DialogueManager::inform(const Program& program, const SpeechAct& request, const Peer& from) {
  const Clingo::Symbol key = informGuard(0, from.id, request.id).arguments()[1];
  if (std::any_of(taught_.begin(), taught_.end(),
                  [&](Clingo::Symbol g) { return g.arguments()[1] == key; })) {
    return Status{true, "already taught"};  // resent after a restart
  }
  const Clingo::Symbol guard = informGuard(nextSequence_++, from.id, request.id);
  const std::string origin = "inform " + std::to_string(request.id) + " from " + from.name;
  const GuardedProgram guarded = guardProgram(program.text, guard, origin);
  if (auto reason = policy_.checkInform(from, guarded.heads)) {
    return Status{false, *reason};
  }
  // add() and ground() refuse bad input and leave the knowledge base as it was.
  const std::string section = sectionOf(from.id, request.id);
  kb_.add(section, {}, guarded.text, origin);
  kb_.ground(section);
  kb_.assignExternal(guard, Clingo::TruthValue::True);
  if (consistent()) {
    taught_.push_back(guard);
    return Status{true, "taught"};
  }
  if (program.exception) {
    return overrideConflicts(guard, taught_);
  }
  kb_.releaseExternal(guard);
  consistent();  // the latest models are those without the refused rules again
  return Status{false,
                "refused: it would make the knowledge base inconsistent (no answer set); send it "
                "as an exception to let it override earlier taught knowledge"};
}

Status DialogueManager::overrideConflicts(Clingo::Symbol guard,
                                          const std::vector<Clingo::Symbol>& earlier) {
  // Switch earlier Informs off, newest first, until the knowledge base is consistent; then switch
  // back on every one that is not needed off.
  std::vector<Clingo::Symbol> off;
  bool restored = false;
  for (auto it = earlier.rbegin(); it != earlier.rend() && !restored; ++it) {
    kb_.assignExternal(*it, Clingo::TruthValue::False);
    off.push_back(*it);
    restored = consistent();
  }
  if (!restored) {
    for (auto g : off) {
      kb_.assignExternal(g, Clingo::TruthValue::True);
    }
    kb_.releaseExternal(guard);
    consistent();
    return Status{false,
                  "refused: it contradicts knowledge that was not taught, so no exception helps"};
  }
  std::vector<Clingo::Symbol> overridden;
  for (auto g : off) {
    kb_.assignExternal(g, Clingo::TruthValue::True);
    if (!consistent()) {
      kb_.assignExternal(g, Clingo::TruthValue::False);
      overridden.push_back(g);
    }
  }
  consistent();
  std::string names;
  for (auto g : overridden) {
    kb_.releaseExternal(g);
    taught_.erase(std::remove(taught_.begin(), taught_.end(), g), taught_.end());
    names += (names.empty() ? "" : ", ") + g.to_string();
  }
  taught_.push_back(guard);
  return Status{true, "taught as an exception, overriding " + names};
}

Content DialogueManager::query(const SpeechAct& request, const Peer& from) {
  if (auto reason = policy_.checkQuery(from)) {
    return Status{false, *reason};
  }
  if (const auto* filter = std::get_if<FilterRequest>(&request.content)) {
    const auto q = kb::FilterQuery::parse(filter->templates);
    kb_.solve();
    return toAnswer(kb_.filter(q));
  }
  const auto& extension = std::get<ExtensionRequest>(request.content);
  const auto templates =
      extension.templates.empty() ? kb::FilterQuery{} : kb::FilterQuery::parse(extension.templates);
  const kb::QueryId id =
      kb_.extend(extension.rules, templates, kb::Lifetime::untilUnregistered(), {},
                 "query " + std::to_string(request.id) + " from " + from.name);
  Answer answer;
  try {
    kb_.solve();
    answer = toAnswer(kb_.extensionAnswer(id));
  } catch (...) {
    kb_.unregister(id);
    throw;
  }
  kb_.unregister(id);
  return answer;
}

Status DialogueManager::command(const Task& task, const SpeechAct& request, const Peer& from) {
  if (auto reason = policy_.checkCommand(from)) {
    return Status{false, *reason};
  }
  const auto number = tasks_.push(from.id, request.id, task, clock_.now());
  return Status{true, "queued as task " + std::to_string(number)};
}

}  // namespace knowteam::dialogue
