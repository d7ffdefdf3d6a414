// knowteam agent: one KnowTeam agent (libs/agent) from its configuration, until SIGINT/SIGTERM,
// or cycle by cycle on standard input (--step).
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <optional>
#include <poll.h>
#include <sstream>
#include <unistd.h>

#include "AgentConsole.hpp"
#include "Commands.hpp"
#include "knowteam/agent/Agent.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/dialogue/DialogueAgent.hpp"
#include "knowteam/dialogue/DialogueManager.hpp"
#include "knowteam/engine/runtime/Engine.hpp"

namespace knowteam::cli {

namespace {

struct AgentOptions {
  std::string config;
  bool step = false;
  bool rules = false;
  double reportSeconds = 0;  // print the state this often (0: never)
};

std::mutex outputMutex;

void say(const std::string& line) {
  std::lock_guard lock(outputMutex);
  std::cout << line << std::endl;
}

agent::AgentSeams printingSeams() {
  agent::AgentSeams seams;
  seams.onCommand = [](const std::string& sender, std::uint64_t number, const std::string& name,
                       const std::vector<std::pair<std::string, std::string>>& parameters) {
    std::string line = "task " + std::to_string(number) + " from " + sender + ": " + name;
    for (const auto& [k, v] : parameters) {
      line += " " + k + "=" + v;
    }
    say(line);
  };
  return seams;
}

void announce(agent::Agent& a) {
  const auto& c = a.config();
  std::string line = "agent " + a.name() + " (id " + a.id().toString() + ")";
  if (c.dialogue) {
    const auto bound = a.boundAddresses();
    line += " listening: inbox " + bound.at(0) + ", outbox " + bound.at(1) + "; " +
            std::to_string(a.dialogue()->taught().size()) + " taught informs in force";
  }
  if (a.engine() != nullptr) {
    line += (c.dialogue ? "; " : ": ") + std::string("plans ") + c.plans->master + " at " +
            fmt::format("{:g}", c.plans->frequency) + " Hz";
  }
  say(line);
}

std::string state(agent::Agent& a) {
  nlohmann::json j = {{"agent", a.name()}, {"cycles", a.cycles()}};
  if (auto* e = a.engine()) {
    const auto snapshot = e->snapshot();
    j["plan"] = snapshot.toJson();
    nlohmann::json team = nlohmann::json::array();
    for (const auto id : e->team()) {
      team.push_back(id.value());
    }
    j["team"] = team;
    j["role"] = e->role() != nullptr ? e->role()->name : "";
  }
  j["world"] = a.world().entries();
  j["taught"] = a.knowledge().lessons().size();
  return j.dump();
}

bool stopSignalled(const sigset_t& stopSignals) {
  const timespec now{0, 0};
  return sigtimedwait(&stopSignals, nullptr, &now) > 0;
}

// The next line of standard input; nullopt at its end or on SIGINT/SIGTERM (polled while waiting).
std::optional<std::string> nextLine(const sigset_t& stopSignals) {
  for (;;) {
    if (stopSignalled(stopSignals)) {
      return std::nullopt;
    }
    pollfd input{STDIN_FILENO, POLLIN, 0};
    if (std::cin.rdbuf()->in_avail() > 0 || ::poll(&input, 1, 100) > 0) {
      std::string line;
      if (!std::getline(std::cin, line)) {
        return std::nullopt;
      }
      return line;
    }
  }
}

// --step: one command a line: `step [N]` runs N cycles (a simulated clock advances by one period
// before each), `state` prints the agent as JSON, `quit` (or the end of input, or SIGINT/SIGTERM)
// stops.
void stepMode(agent::Agent& a, const sigset_t& stopSignals) {
  const double frequency = a.config().plans ? a.config().plans->frequency : 30.0;
  auto* simulated = dynamic_cast<SimulatedClock*>(&a.clock());
  while (const auto next = nextLine(stopSignals)) {
    const std::string& line = *next;
    std::istringstream words(line);
    std::string command;
    words >> command;
    if (command == "step") {
      long n = 1;
      std::string count, rest;
      if (words >> count) {
        char* end = nullptr;
        n = std::strtol(count.c_str(), &end, 10);
        if (*end != '\0' || n < 1 || n > 1'000'000 || (words >> rest)) {
          say("step takes one number of cycles, 1 to 1000000, not '" + line.substr(5) + "'");
          continue;
        }
      }
      for (long i = 0; i < n; ++i) {
        if (simulated != nullptr) {
          simulated->advance(fromSeconds(1.0 / frequency));
        }
        a.step();
      }
      say("stepped " + std::to_string(a.cycles()));
    } else if (command == "state") {
      say("state " + state(a));
    } else if (command == "quit") {
      return;
    } else if (!command.empty()) {
      say("unknown: " + command + " (step [N] | state | quit)");
    }
  }
}

// Until SIGINT or SIGTERM; with a report period, prints `state {...}` at that period meanwhile.
void waitForStopSignal(const sigset_t& stopSignals, agent::Agent& a, double reportSeconds) {
  const double period = reportSeconds > 0 ? reportSeconds : 3600.0;
  timespec wait{};
  wait.tv_sec = static_cast<time_t>(period);
  wait.tv_nsec = static_cast<long>((period - static_cast<double>(wait.tv_sec)) * 1e9);
  for (;;) {
    if (sigtimedwait(&stopSignals, nullptr, &wait) > 0) {
      return;
    }
    if (reportSeconds > 0) {
      say("state " + state(a));
    }
  }
}

void runAgent(const AgentOptions& o) {
  // Block the stop signals before any thread starts, so that only the wait below sees them.
  sigset_t stopSignals;
  sigemptyset(&stopSignals);
  sigaddset(&stopSignals, SIGINT);
  sigaddset(&stopSignals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stopSignals, nullptr);

  agent::Agent a(agent::loadAgentConfig(o.config), printingSeams());
  std::unique_ptr<AgentConsole> console;
  if (a.speech() != nullptr) {
    // The knowledge-base console for the teachers (knowteam studio --kb-connect, knowteam teach
    // console ...), on the same sockets as the speech acts.
    console = std::make_unique<AgentConsole>(a.knowledge(), a.name(),
                                             a.config().dialogue->policy.teachers);
    a.speech()->serveConsole(
        [c = console.get()](const dialogue::SpeechAct& request, const dialogue::Peer& from) {
          return c->handle(request, from);
        });
  }
  if (o.rules && a.engine() != nullptr) {
    a.engine()->ruleLog().setListener(
        [name = a.name()](const engine::RuleApplication& r) { say(r.toString()); });
  }
  if (o.step) {
    a.step();  // opens the sockets
    announce(a);
    stepMode(a, stopSignals);
  } else {
    a.start();
    announce(a);
    waitForStopSignal(stopSignals, a, o.reportSeconds);
  }
  a.stop();
  say("agent " + a.name() + " stopped");
}

}  // namespace

void addAgentCommand(CLI::App& app) {
  auto o = std::make_shared<AgentOptions>();
  auto* agent = app.add_subcommand(
      "agent",
      "Run a KnowTeam agent (plans, knowledge base, speech acts, world model, team) from its "
      "configuration, until SIGINT/SIGTERM");
  agent
      ->add_option("--config", o->config,
                   "Agent configuration (YAML or JSON, docs/formats/agent-config.md)")
      ->required();
  agent->add_flag("--step", o->step,
                  "Run cycle by cycle, as standard input says: step [N] | state | quit");
  agent->add_flag("--rules", o->rules, "Print the engine's rule applications");
  agent
      ->add_option("--report", o->reportSeconds,
                   "Print the agent's state as `state JSON` every this many seconds")
      ->check(CLI::Range(0.01, 3600.0));
  agent->callback([o] { runAgent(*o); });
}

}  // namespace knowteam::cli
