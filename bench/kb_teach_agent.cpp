// bench/kb_teach, end to end: an agent composed as `knowteam agent` composes it (a knowledge base
// on its journal, synced; DialogueManager; DialogueAgent with its act log, synced) bound on
// ipc://, and teachers as DialogueAgent clients in the same process, each on its own thread.
#include <cstdio>
#include <latch>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "KbTeach.hpp"
#include "knowteam/core/SystemClock.hpp"
#include "knowteam/dialogue/DialogueAgent.hpp"

namespace knowteam::bench::teach {

namespace {

using namespace dialogue;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

Peer peerOf(const Identity& identity, PeerRole role) {
  return Peer{identity.id, identity.name, identity.keys.publicKey, role};
}

// Logs what `knowteam agent` logs (an info line per request), to /dev/null.
class NullLog {
 public:
  NullLog() : file_(std::fopen("/dev/null", "w")) {}
  ~NullLog() {
    sink_.reset();
    std::fclose(file_);
  }
  NullLog(const NullLog&) = delete;
  NullLog& operator=(const NullLog&) = delete;
  Logger logger(const std::string& name) const { return Logger(name, sink_); }

 private:
  std::FILE* file_;
  std::shared_ptr<StreamSink> sink_ = std::make_shared<StreamSink>(file_);
};

kb::KnowledgeBaseOptions kbOptions(const fs::path& journal, const Logger& log) {
  kb::KnowledgeBaseOptions o;
  o.journal = journal;
  o.syncJournal = true;
  o.log = log;
  return o;
}

AccessPolicy policyOf(const std::vector<Identity>& teachers) {
  AccessPolicy policy;
  for (const auto& t : teachers) {
    policy.teachers.insert(t.id);
  }
  return policy;
}

Directory directoryOf(const std::vector<Identity>& teachers) {
  Directory peers;
  for (const auto& t : teachers) {
    peers.add(peerOf(t, PeerRole::Human));
  }
  return peers;
}

// The act log next to the journal, as `knowteam agent` keeps it, synced; no rate limit (the
// default, 50 a second per peer, would refuse a single teacher's back-to-back Informs).
DialogueAgentOptions agentOptions(const fs::path& journal) {
  DialogueAgentOptions o;
  o.admission.actLog = journal.string() + ".acts";
  o.admission.syncActLog = true;
  o.admission.rate.perSecond = 0;
  return o;
}

class Agent {
 public:
  Agent(net::Context& context, Clock& clock, const fs::path& journal, const Identity& self,
        const std::vector<Identity>& teachers)
      : log_(nullLog_.logger(self.name)),
        kb_(kbOptions(journal, log_.child("kb"))),
        manager_(self.id, kb_, policyOf(teachers), tasks_, clock, log_.child("dialogue")),
        agent_(context, self, directoryOf(teachers), clock, &manager_, agentOptions(journal),
               log_.child("dialogue")) {
    inbox_ = agent_.bindInbox("ipc://" + (journal.parent_path() / "inbox").string());
    outbox_ = agent_.bind("ipc://" + (journal.parent_path() / "outbox").string());
    agent_.start();
  }

  kb::KnowledgeBase& kb() { return kb_; }
  DialogueAgent& dialogue() { return agent_; }
  const std::string& inbox() const { return inbox_; }
  const std::string& outbox() const { return outbox_; }

 private:
  NullLog nullLog_;
  Logger log_;
  kb::KnowledgeBase kb_;
  TaskQueue tasks_;
  DialogueManager manager_;
  DialogueAgent agent_;
  std::string inbox_, outbox_;
};

// PUB/SUB subscriptions reach the publisher asynchronously: ask until one round trip worked.
void reach(DialogueAgent& client, AgentId agent) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    try {
      client.request(agent, Performative::Query, FilterRequest{"room(room1)"}, 100ms).get();
      return;
    } catch (const DialogueTimeout&) {
    }
  }
  throw std::runtime_error(client.identity().name + " never reached the agent");
}

std::unique_ptr<DialogueAgent> teacherClient(net::Context& context, Clock& clock,
                                             const Identity& teacher, const Identity& agentId,
                                             const Agent& agent) {
  Directory peers;
  peers.add(peerOf(agentId, PeerRole::Teammate));
  auto client = std::make_unique<DialogueAgent>(context, teacher, peers, clock);
  client->connectToInbox(agent.inbox());
  client->connect(agent.outbox());
  client->start();
  reach(*client, agentId.id);
  return client;
}

// What the teachers' threads found wrong (a refused Inform, a timeout), reported after the run.
class Failures {
 public:
  void add(const std::string& what) {
    std::lock_guard lock(mutex_);
    if (first_.empty()) {
      first_ = what;
    }
  }
  void rethrow() const {
    if (!first_.empty()) {
      throw std::runtime_error(first_);
    }
  }

 private:
  std::mutex mutex_;
  std::string first_;
};

// One teacher's share: the next Inform of the run, one after another, as `knowteam teach` sends
// them (resent every `resend` until the reply arrives).
void teachShare(DialogueAgent& client, AgentId agent, Workload w, InformCounter& counter,
                Duration resend, std::vector<double>& ms, Failures& failures) {
  try {
    while (const auto next = counter.next()) {
      const std::size_t k = *next;
      const auto start = std::chrono::steady_clock::now();
      const SpeechAct reply = client.requestReliably(
          agent, Performative::Inform, Program{measuredRules(w, k), false}, 120s, resend);
      ms.push_back(msSince(start));
      const auto* status = std::get_if<Status>(&reply.content);
      if (status == nullptr || !status->accepted) {
        failures.add("Inform " + std::to_string(k) +
                     " refused: " + (status ? status->reason : std::string("no status")));
      }
    }
  } catch (const std::exception& e) {
    failures.add(client.identity().name + ": " + e.what());
  }
}

}  // namespace

Run teachOverNetwork(const fs::path& journal, const Identity& agentId,
                     const std::vector<Identity>& teachers, std::size_t teacherCount, Workload w,
                     const Pace& pace, std::chrono::milliseconds resend) {
  net::Context context;
  SystemClock clock;
  Agent agent(context, clock, journal, agentId, teachers);
  std::vector<std::unique_ptr<DialogueAgent>> clients;
  for (std::size_t t = 0; t < teacherCount; ++t) {
    clients.push_back(teacherClient(context, clock, teachers[t], agentId, agent));
  }
  const auto before = agent.kb().statistics();
  const auto resendsBefore = agent.dialogue().duplicatesAnswered();
  std::vector<std::vector<double>> ms(teacherCount);
  Failures failures;
  std::latch ready(static_cast<std::ptrdiff_t>(teacherCount) + 1);
  std::chrono::steady_clock::time_point start;
  std::optional<InformCounter> counter;
  {
    std::vector<std::jthread> threads;
    for (std::size_t t = 0; t < teacherCount; ++t) {
      threads.emplace_back([&, t] {
        ready.arrive_and_wait();
        teachShare(*clients[t], agentId.id, w, *counter, resend, ms[t], failures);
      });
    }
    start = std::chrono::steady_clock::now();
    counter.emplace(pace.restarted());
    ready.arrive_and_wait();
  }
  Run run;
  run.seconds = msSince(start) / 1e3;
  failures.rethrow();
  for (const auto& share : ms) {
    run.ms.insert(run.ms.end(), share.begin(), share.end());
  }
  addStatistics(run, before, agent.kb().statistics());
  run.missed = missedGraspable(agent.kb().solve(1).models.at(0).symbols);
  run.resends = agent.dialogue().duplicatesAnswered() - resendsBefore;
  return run;
}

}  // namespace knowteam::bench::teach
