#include "knowteam/dialogue/DialogueManager.hpp"

#include <nlohmann/json.hpp>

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

std::string informKey(AgentId sender, std::uint64_t actId) {
  return sender.toString() + "-" + std::to_string(actId);
}

bool isInformGuard(Clingo::Symbol guard) {
  return guard.type() == Clingo::SymbolType::Function &&
         std::string_view(guard.name()) == "informed" && guard.arguments().size() == 2 &&
         guard.arguments()[0].type() == Clingo::SymbolType::Number &&
         guard.arguments()[1].type() == Clingo::SymbolType::String;
}

std::string keyOf(Clingo::Symbol guard) {
  return guard.arguments()[1].string();
}

Status statusOf(const kb::LessonOutcome& outcome) {
  if (!outcome.accepted) {
    return Status{false, "refused: " + outcome.reason};
  }
  if (outcome.overridden.empty()) {
    return Status{true, "taught"};
  }
  std::string names;
  for (auto g : outcome.overridden) {
    names += (names.empty() ? "" : ", ") + g.to_string();
  }
  return Status{true, "taught as an exception, overriding " + names};
}

// What the journal keeps with a lesson: who taught it, when, and the reply they got.
std::string noteOf(const Peer& from, const SpeechAct& request, const Status& reply) {
  return nlohmann::json{{"sender", from.id.toString()},
                        {"act", request.id},
                        {"timeNs", request.timeNs},
                        {"accepted", reply.accepted},
                        {"reason", reply.reason}}
      .dump();
}

Status statusFromNote(const std::string& note) {
  try {
    const auto j = nlohmann::json::parse(note);
    return Status{j.at("accepted").get<bool>(), j.at("reason").get<std::string>()};
  } catch (const std::exception&) {
    return Status{true, "taught"};  // a lesson without a note: taught before notes were kept
  }
}

}  // namespace

Clingo::Symbol informGuard(std::uint64_t sequence, AgentId sender, std::uint64_t actId) {
  const std::string key = informKey(sender, actId);
  return Clingo::Function(
      "informed", {Clingo::Number(static_cast<int>(sequence)), Clingo::String(key.c_str())});
}

DialogueManager::DialogueManager(AgentId self, kb::KnowledgeBase& kb, AccessPolicy policy,
                                 TaskQueue& tasks, const Clock& clock, Logger log)
    : DialogueManager(self, kb, std::move(policy), tasks, clock, DialogueManagerOptions{},
                      std::move(log)) {}

DialogueManager::DialogueManager(AgentId self, kb::KnowledgeBase& kb, AccessPolicy policy,
                                 TaskQueue& tasks, const Clock& clock,
                                 DialogueManagerOptions options, Logger log)
    : self_(self),
      kb_(kb),
      policy_(std::move(policy)),
      tasks_(tasks),
      clock_(clock),
      options_(options),
      log_(std::move(log)),
      nextReplyId_(std::random_device{}() | 1ULL) {
  // After a restart the knowledge base's journal has brought the lessons back, each with the
  // reply its teacher got: a resent Inform is answered with it again.
  for (const auto& lesson : kb_.lessons()) {
    if (!isInformGuard(lesson.guard)) {
      continue;
    }
    taught_.push_back(lesson.guard);
    replies_.emplace(keyOf(lesson.guard), statusFromNote(lesson.note));
    nextSequence_ = std::max<std::uint64_t>(
        nextSequence_, static_cast<std::uint64_t>(lesson.guard.arguments()[0].number()) + 1);
  }
}

std::vector<Clingo::Symbol> DialogueManager::taught() const {
  std::lock_guard lock(mutex_);
  return taught_;
}

SpeechAct DialogueManager::handle(const SpeechAct& request, const Peer& from) {
  std::lock_guard lock(mutex_);
  const auto key = std::make_pair(from.id, request.id);
  if (auto it = requestReplies_.find(key); it != requestReplies_.end()) {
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
  requestReplies_.emplace(key, reply);
  replyOrder_.push_back(key);
  if (replyOrder_.size() > kRememberedReplies) {
    requestReplies_.erase(replyOrder_.front());
    replyOrder_.pop_front();
  }
  const auto* status = std::get_if<Status>(&reply.content);
  log_.info("{} {} from {}: {}", toString(request.performative), request.id, from.name,
            status ? (status->accepted ? "accepted" : "refused: " + status->reason)
                   : std::string("answered"));
  return reply;
}

Status DialogueManager::inform(const Program& program, const SpeechAct& request, const Peer& from) {
  const std::string key = informKey(from.id, request.id);
  if (const auto it = replies_.find(key); it != replies_.end()) {
    return it->second;  // resent, also after a restart: taught once, answered as the first time
  }
  const Clingo::Symbol guard = informGuard(nextSequence_++, from.id, request.id);
  const std::string origin = "inform " + std::to_string(request.id) + " from " + from.name;
  const GuardedProgram guarded = guardProgram(program.text, guard, origin);
  if (auto reason = policy_.checkInform(from, guarded)) {
    return Status{false, *reason};
  }
  kb::Lesson lesson;
  lesson.section = sectionOf(from.id, request.id);
  lesson.guard = guard;
  lesson.text = guarded.text;
  lesson.origin = origin;
  lesson.exception = program.exception;
  lesson.budget = options_.inform;
  if (!policy_.teachers.contains(from.id)) {
    // Who is no teacher may take back only what they taught themselves.
    const std::string own = from.id.toString() + "-";
    lesson.mayOverride = [own](Clingo::Symbol g) {
      return isInformGuard(g) && keyOf(g).rfind(own, 0) == 0;
    };
  }
  lesson.note = [&](const kb::LessonOutcome& outcome) {
    return noteOf(from, request, statusOf(outcome));
  };
  // Refused input throws InputError and leaves the knowledge base as it was.
  const kb::LessonOutcome outcome = kb_.teach(lesson);
  const Status status = statusOf(outcome);
  if (outcome.accepted) {
    for (auto g : outcome.overridden) {
      std::erase(taught_, g);
    }
    taught_.push_back(guard);
    replies_.emplace(key, status);
  }
  return status;
}

Content DialogueManager::query(const SpeechAct& request, const Peer& from) {
  if (auto reason = policy_.checkQuery(from)) {
    return Status{false, *reason};
  }
  kb::SolveOptions solve;
  solve.timeLimit = options_.query.solveTime;
  const auto solved = [&] {
    if (kb_.solve(solve).interrupted) {
      throw kb::BudgetExceeded("answering it takes longer than " +
                               std::to_string(solve.timeLimit->count()) +
                               " ms (the budget of a request)");
    }
  };
  if (const auto* filter = std::get_if<FilterRequest>(&request.content)) {
    const auto q = kb::FilterQuery::parse(filter->templates);
    solved();
    return toAnswer(kb_.filter(q));
  }
  const auto& extension = std::get<ExtensionRequest>(request.content);
  const auto templates =
      extension.templates.empty() ? kb::FilterQuery{} : kb::FilterQuery::parse(extension.templates);
  const kb::QueryId id =
      kb_.extend(extension.rules, templates, kb::Lifetime::untilUnregistered(), {},
                 "query " + std::to_string(request.id) + " from " + from.name, options_.query);
  Answer answer;
  try {
    solved();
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
