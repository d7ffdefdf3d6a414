#include "AgentConsole.hpp"

#include <random>

#include "knowteam/core/Error.hpp"
#include "knowteam/dialogue/GuardedProgram.hpp"

namespace knowteam::cli {

namespace {

std::string firstWord(const std::string& command) {
  const auto begin = command.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) {
    return {};
  }
  return command.substr(begin, command.find_first_of(" \t\r\n", begin) - begin);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) {
      out.push_back(line);
    }
  }
  return out;
}

// The answer sets as the console shows them: without its own guards (kt_console(...)), which are
// bookkeeping, not knowledge. Atoms are separated by one space, lines by newlines.
std::string withoutGuards(const std::string& answerSets, const std::string& sessionKey) {
  const std::string guard = "kt_console(\"" + sessionKey + "\",";
  std::istringstream in(answerSets);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::istringstream atoms(line);
    std::string kept;
    for (std::string atom; std::getline(atoms, atom, ' ');) {
      if (!atom.starts_with(guard)) {
        kept += (kept.empty() ? "" : " ") + atom;
      }
    }
    out += kept + "\n";
  }
  return out;
}

}  // namespace

// One thing a command changed, and what taking it back needs (a plain struct: GCC 12 warns
// wrongly about moved-from std::variants of these).
struct AgentConsole::Change {
  enum class Kind { AddRules, EnableGuards, Assign, QueryAdded, QueryActive, Irreversible };
  Kind kind = Kind::Irreversible;
  std::size_t addition = 0;                                       // AddRules
  std::vector<std::pair<std::size_t, Clingo::Symbol>> instances;  // EnableGuards
  Clingo::Symbol atom;                                            // Assign
  Clingo::TruthValue previous = Clingo::TruthValue::False;        // Assign
  kb::QueryId id = 0;                                             // QueryAdded, QueryActive
  bool active = false;                                            // QueryActive
  std::string command;                                            // Irreversible
};

struct AgentConsole::Recorder final : KbSessionObserver {
  explicit Recorder(AgentConsole& console) : console_(console) {}

  void record(Change change) {
    if (current != nullptr) {
      current->push_back(std::move(change));
    }
  }

  std::string adding(const std::string& section, const std::vector<std::string>& params,
                     std::string rules) override {
    std::vector<Clingo::Symbol> args{Clingo::String(console_.sessionKey_.c_str()),
                                     Clingo::Number(static_cast<int>(console_.additions_.size()))};
    for (const auto& p : params) {
      args.push_back(Clingo::Function(p.c_str(), {}));
    }
    const auto guard = Clingo::Function("kt_console", args);
    auto guarded = dialogue::guardProgram(rules, guard, "<" + section + ">",
                                          dialogue::GuardOptions{true, true});
    console_.additions_.push_back(Addition{guard, section, params.size(), {}, false});
    Change change;
    change.kind = Change::Kind::AddRules;
    change.addition = console_.additions_.size() - 1;
    record(std::move(change));
    return std::move(guarded.text);
  }

  void grounded(const std::vector<kb::ProgramPart>& parts) override {
    Change enabled;
    enabled.kind = Change::Kind::EnableGuards;
    for (const auto& part : parts) {
      for (std::size_t i = 0; i < console_.additions_.size(); ++i) {
        auto& a = console_.additions_[i];
        if (a.withdrawn || a.section != part.section || a.params != part.args.size()) {
          continue;
        }
        const auto fixed = a.guard.arguments();
        std::vector<Clingo::Symbol> args{fixed[0], fixed[1]};
        args.insert(args.end(), part.args.begin(), part.args.end());
        const auto instance = Clingo::Function("kt_console", args);
        if (a.enabled.count(instance) > 0) {
          continue;
        }
        try {
          console_.kb_.assignExternal(instance, Clingo::TruthValue::True);
        } catch (const Error&) {
          continue;  // not grounded by this step
        }
        a.enabled.insert(instance);
        enabled.instances.emplace_back(i, instance);
      }
    }
    if (!enabled.instances.empty()) {
      record(Change{std::move(enabled)});
    }
  }

  void assigned(Clingo::Symbol atom, Clingo::TruthValue value) override {
    const auto known = console_.assigned_.find(atom);
    const auto previous =
        known == console_.assigned_.end() ? Clingo::TruthValue::False : known->second;
    console_.assigned_[atom] = value;
    Change change;
    change.kind = Change::Kind::Assign;
    change.atom = atom;
    change.previous = previous;
    record(std::move(change));
  }

  void queryAdded(kb::QueryId id) override {
    Change change;
    change.kind = Change::Kind::QueryAdded;
    change.id = id;
    record(std::move(change));
  }
  void queryActive(kb::QueryId id, bool active) override {
    Change change;
    change.kind = Change::Kind::QueryActive;
    change.id = id;
    change.active = active;
    record(std::move(change));
  }
  void irreversible(const std::string& command) override {
    Change change;
    change.kind = Change::Kind::Irreversible;
    change.command = command;
    record(std::move(change));
  }
  bool filesAllowed() const override { return false; }

  std::vector<Change>* current = nullptr;

 private:
  AgentConsole& console_;
};

AgentConsole::AgentConsole(kb::KnowledgeBase& kb, std::string agentName, std::set<AgentId> teachers)
    : kb_(kb),
      agentName_(std::move(agentName)),
      teachers_(std::move(teachers)),
      recorder_(std::make_unique<Recorder>(*this)),
      session_(kb_, out_) {
  std::random_device random;
  std::ostringstream key;
  key << std::hex << random() << random();
  sessionKey_ = key.str();
  session_.observe(recorder_.get());
}

AgentConsole::~AgentConsole() = default;

std::string AgentConsole::quietly(const std::string& command) {
  out_.str("");
  out_.clear();
  try {
    session_.run(command);
    return out_.str();
  } catch (const Error& e) {
    return std::string("(") + e.what() + ")";
  }
}

dialogue::ConsoleReply AgentConsole::describe(bool ok, std::string output, std::string error) {
  dialogue::ConsoleReply reply;
  reply.ok = ok;
  reply.output = std::move(output);
  reply.error = std::move(error);
  for (const auto& e : history_) {
    reply.history.push_back(e.command);
  }
  reply.statistics = quietly("stats");
  reply.models = models_;
  reply.queries = lines(quietly("queries"));
  return reply;
}

void AgentConsole::takeBack(std::vector<Change>& changes) {
  for (auto it = changes.rbegin(); it != changes.rend(); ++it) {
    const Change& c = *it;
    switch (c.kind) {
      case Change::Kind::AddRules: {
        auto& a = additions_[c.addition];
        for (auto instance : a.enabled) {
          kb_.releaseExternal(instance);
        }
        a.enabled.clear();
        a.withdrawn = true;
        break;
      }
      case Change::Kind::EnableGuards:
        for (const auto& [index, instance] : c.instances) {
          if (additions_[index].enabled.erase(instance) > 0) {
            kb_.assignExternal(instance, Clingo::TruthValue::False);
          }
        }
        break;
      case Change::Kind::Assign:
        kb_.assignExternal(c.atom, c.previous);
        assigned_[c.atom] = c.previous;
        break;
      case Change::Kind::QueryAdded:
        try {
          kb_.unregister(c.id);
        } catch (const Error&) {
          // its lifetime ended already
        }
        break;
      case Change::Kind::QueryActive:
        kb_.setQueryActive(c.id, !c.active);
        break;
      case Change::Kind::Irreversible:
        break;
    }
  }
  changes.clear();
}

dialogue::ConsoleReply AgentConsole::run(const std::string& command) {
  std::lock_guard lock(mutex_);
  std::vector<Change> changes;
  recorder_->current = &changes;
  out_.str("");
  out_.clear();
  try {
    session_.run(command);
  } catch (const Error& e) {
    recorder_->current = nullptr;
    const std::string error = e.what();
    takeBack(changes);  // all or nothing, as for one change of the knowledge base
    return describe(false, "", error);
  }
  recorder_->current = nullptr;
  std::string output = out_.str();
  const auto first = firstWord(command);
  if (first == "solve" || first == "models") {
    output = withoutGuards(output, sessionKey_);
    models_ = output;
  }
  history_.push_back(Entry{command, std::move(changes)});
  return describe(true, std::move(output), "");
}

dialogue::ConsoleReply AgentConsole::undo() {
  std::lock_guard lock(mutex_);
  std::size_t last = history_.size();
  while (last > 0 && history_[last - 1].changes.empty()) {
    --last;
  }
  if (last == 0) {
    return describe(false, "", "nothing to undo: no command in the history changed anything");
  }
  auto& entry = history_[last - 1];
  for (const auto& c : entry.changes) {
    if (c.kind == Change::Kind::Irreversible) {
      return describe(false, "",
                      "cannot undo '" + c.command +
                          "': clingo cannot take back a released external, an unregistered "
                          "query, a configuration or a compaction");
    }
  }
  const std::string command = entry.command;
  takeBack(entry.changes);
  history_.resize(last - 1);
  models_ = withoutGuards(quietly("solve"), sessionKey_);
  return describe(true, "undone: " + command, "");
}

dialogue::ConsoleReply AgentConsole::state() {
  std::lock_guard lock(mutex_);
  return describe(true, "", "");
}

dialogue::ConsoleReply AgentConsole::handle(const dialogue::SpeechAct& request,
                                            const dialogue::Peer& from) {
  std::lock_guard lock(mutex_);
  if (teachers_.count(from.id) == 0) {
    dialogue::ConsoleReply refusal;
    refusal.error = "refused: " + from.name + " is not a teacher of " + agentName_ +
                    "; only the teachers in its configuration may use its console";
    return refusal;
  }
  const auto key = std::make_pair(from.id, request.id);
  if (auto it = replies_.find(key); it != replies_.end()) {
    return it->second;
  }
  const auto& console = std::get<dialogue::ConsoleRequest>(request.content);
  dialogue::ConsoleReply reply = console.op == dialogue::ConsoleOp::Run    ? run(console.command)
                                 : console.op == dialogue::ConsoleOp::Undo ? undo()
                                                                           : state();
  replies_.emplace(key, reply);
  replyOrder_.push_back(key);
  if (replyOrder_.size() > kRememberedReplies) {
    replies_.erase(replyOrder_.front());
    replyOrder_.pop_front();
  }
  return reply;
}

}  // namespace knowteam::cli
