// Agent iteration against a bare engine (issue 20). One agent of the example team
// (examples/teams/tidyup: its plans, knowledge base kb/tidy.lp on a journal, world model, plugin,
// dialogue with inbox and outbox bound on tcp loopback) with `clock: simulated` and
// `plans.threading: inline`, stepped N cycles with Agent::step(), the clock advanced by one period
// (1/30 s) before each; against a bare engine::Engine on the same plans with the same
// implementations (the standard library, the runtime's knowledge behaviours, the ASP condition on
// a knowledge base of the same program, the CSP condition as the agent binds it, the same
// solvers) stepped N iterations on its own SimulatedClock, in the same run, repetitions
// interleaved. The plugin's Patrol and Carry are replaced in both by stand-ins that do nothing
// (AgentBench.hpp), so that the knowledge base, the world model and the dialogue are idle:
// configured, nothing arriving. Reported: ns per iteration, median and p99 over repetitions
// (each the mean of N iterations) and over single iterations, and the ratio agent / engine.
// Then the parts of the agent's cycle, each timed on its own inside a replica of the cycle
// (libs/agent/src/AgentCycle.cpp: task queue, world model, knowledge-base check, engine), and two
// cases that are not idle: the plugin's own behaviours (Patrol feeds the world model at 2 Hz; the
// externals it sets change only in the first seconds, which the warm-up covers), and the team
// channel bound (against a bare engine with the same NetworkTeamChannel).
//   build/bin/bench/agent_step [OUTDIR] [CYCLES] [REPETITIONS]
// CYCLES per repetition (default 3000, 100 s of simulated time), REPETITIONS per case (default
// 101). Goal: an agent iteration costs at most 1.2x a bare engine iteration (medians).
#include <cstdio>
#include <functional>
#include <optional>
#include <sstream>

#include "AgentBench.hpp"
#include "BenchTable.hpp"
#include "knowteam/agent/Agent.hpp"
#include "knowteam/agent/KnowledgeBehaviours.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/dialogue/TaskQueue.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"
#include "knowteam/engine/runtime/Engine.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/net/NetworkTeamChannel.hpp"
#include "knowteam/solvers/asp/AspCondition.hpp"
#include "knowteam/solvers/asp/AspSolver.hpp"
#include "knowteam/solvers/csp/CspEngineSolver.hpp"
#include "knowteam/solvers/simple/SimpleSolver.hpp"
#include "knowteam/worldmodel/WorldModel.hpp"

using namespace knowteam;
using namespace knowteam::bench::agentrt;
using nlohmann::json;

namespace {

const Duration kPeriod = fromSeconds(1.0 / 30.0);

std::string readFile(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A bare engine on the example's plans with the implementations the agent binds
// (libs/agent/src/AgentEngine.cpp), on a knowledge base of the same program, solved once.
struct BareEngine {
  SimulatedClock clock;
  std::unique_ptr<engine::model::Model> model;
  kb::KnowledgeBase knowledge;
  engine::ImplementationRegistry registry;
  std::unique_ptr<net::Context> net;
  std::unique_ptr<net::NetworkTeamChannel> channel;
  std::unique_ptr<engine::Engine> engine;

  explicit BareEngine(bool teamChannel) {
    auto loaded = engine::io::PlanLoader().load({exampleDir() / "plans"});
    if (!loaded.ok()) {
      throw std::runtime_error("the example's plans do not load");
    }
    model = std::move(loaded.model);
    knowledge.add("base", {}, readFile(exampleDir() / "kb/tidy.lp"), "tidy.lp");
    knowledge.ground("base");
    registry = engine::ImplementationRegistry::withStandardLibrary();
    agent::KnowledgeServices services;
    services.knowledge = &knowledge;
    agent::registerKnowledgeBehaviours(registry, services);
    registerStandIns(registry);
    solvers::asp::registerAspConditions(registry, *model, knowledge);
    const auto* holds = registry.findCondition({"AlwaysTrue"});
    for (const auto* c : model->conditions()) {
      if ((c->pluginName == "CSP" || c->pluginName == "Simple") &&
          registry.findCondition({c->name, std::to_string(c->id)}) == nullptr) {
        registry.addCondition(std::to_string(c->id), *holds);
      }
    }
    knowledge.solve();
    engine::EngineOptions o;
    o.agent = AgentId::fromName("alpha");
    o.agentName = "alpha";
    o.masterPlan = "Tidy";
    o.capabilities = {{"arm", "yes"}};
    o.threading = engine::BehaviourThreading::Inline;
    engine::EngineSeams seams;
    if (teamChannel) {
      net = std::make_unique<net::Context>();
      net::NetworkTeamChannelOptions c;
      c.name = "alpha";
      c.bind = {"tcp://127.0.0.1:*"};
      channel = std::make_unique<net::NetworkTeamChannel>(*net, c);
      seams.teamChannel = channel.get();
    }
    engine = std::make_unique<engine::Engine>(*model, registry, clock, o, Logger{}, seams);
    engine->registerSolver("asp", std::make_shared<solvers::asp::AspSolver>(knowledge));
    engine->registerSolver("csp", std::make_shared<solvers::csp::CspEngineSolver>());
    engine->registerSolver("simple", std::make_shared<solvers::simple::SimpleSolver>());
  }
};

// An agent of the example on a configuration in `dir`.
struct ExampleAgent {
  std::unique_ptr<agent::Agent> agent;
  SimulatedClock* clock = nullptr;

  ExampleAgent(const fs::path& dir, const std::string& name, bool standIns, bool network) {
    ConfigOptions o;
    o.journal = dir / "state" / (name + ".journal");
    o.simulatedClock = true;
    o.threading = "inline";
    o.frequency = 30;
    o.network = network;
    agent::AgentSeams seams;
    if (standIns) {
      seams.registrations.push_back([](agent::PluginRegistrar& r) { registerStandIns(r); });
    }
    agent = std::make_unique<agent::Agent>(
        agent::loadAgentConfig(writeConfig(dir / (name + ".yaml"), o)), std::move(seams));
    clock = dynamic_cast<SimulatedClock*>(&agent->clock());
    if (clock == nullptr) {
      throw std::runtime_error("clock: simulated did not give a SimulatedClock");
    }
  }
};

// One case's samples: the mean ns per iteration of each repetition, and every single iteration.
struct Samples {
  std::vector<double> repetitions;
  std::vector<double> iterations;

  void run(std::size_t n, const std::function<void()>& advance, const std::function<void()>& step) {
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      advance();
      const auto t0 = SteadyClock::now();
      step();
      const double ns = nsSince(t0);
      iterations.push_back(ns);
      total += ns;
    }
    repetitions.push_back(total / static_cast<double>(n));
  }
  double median() const { return bench::agentrt::median(repetitions); }
  double p99() const { return percentile(repetitions, 0.99); }
  double iterationMedian() const { return bench::agentrt::median(iterations); }
  double iterationP99() const { return percentile(iterations, 0.99); }
};

json toJson(const Samples& s) {
  return {{"repetitions", s.repetitions.size()},
          {"median_ns", s.median()},
          {"p99_ns", s.p99()},
          {"iteration_median_ns", s.iterationMedian()},
          {"iteration_p99_ns", s.iterationP99()},
          {"iteration_max_ns", percentile(s.iterations, 1.0)}};
}

void addPair(bench::Table& table, const std::string& name, const Samples& a,
             const std::string& peer, const Samples& b) {
  table.add({name + ", median of reps", peer + ", median", a.median(), b.median()});
  table.add({name + ", p99 of reps", peer + ", p99", a.p99(), b.p99()});
  table.add(
      {name + ", p99 of iterations", peer + ", p99 iter.", a.iterationP99(), b.iterationP99()});
}

// Where the engine is in the tree, to check that both run the same thing.
std::string states(engine::Engine& e) {
  std::string out;
  for (const auto id : e.snapshot().stateIds()) {
    out += (out.empty() ? "" : ",") + std::to_string(id);
  }
  return out;
}

}  // namespace

int runAll(int argc, char** argv) {
  const fs::path outDir = bench::outputDir(argc, argv);
  const std::size_t cycles = argc > 2 ? std::stoul(argv[2]) : 3000;
  const int repetitions = argc > 3 ? std::stoi(argv[3]) : 101;
  const std::size_t warmUp = 300;
  TempDir dir("knowteam-agent-step");

  // ---- 1. idle agent against the bare engine, repetitions interleaved ------------------------
  ExampleAgent idle(dir.path(), "idle", true, false);
  BareEngine bare(false);
  const auto stepAgent = [&](ExampleAgent& a) { return [&a] { a.agent->step(); }; };
  const auto advanceOf = [](SimulatedClock& c) { return [&c] { c.advance(kPeriod); }; };
  for (std::size_t i = 0; i < warmUp; ++i) {
    idle.clock->advance(kPeriod);
    idle.agent->step();
    bare.clock.advance(kPeriod);
    bare.engine->step();
  }
  const std::string agentStates = states(*idle.agent->engine());
  const std::string bareStates = states(*bare.engine);
  std::printf("agent in states [%s], bare engine in states [%s]\n", agentStates.c_str(),
              bareStates.c_str());
  if (agentStates != bareStates) {
    std::fprintf(stderr, "the agent and the bare engine do not run the same plan tree\n");
    return 1;
  }
  Samples agentIdle, engineBare;
  for (int r = 0; r < repetitions; ++r) {
    agentIdle.run(cycles, advanceOf(*idle.clock), stepAgent(idle));
    engineBare.run(cycles, advanceOf(bare.clock), [&] { bare.engine->step(); });
  }

  // ---- 2. the parts of the idle agent's cycle, each timed, in a replica of the cycle ----------
  // AgentParts::cycle: open() (once), replies.deliver, takeCommands (tasks->next()), world model
  // step, KnowledgeCycle::run (kb.changes() against the last solve's), engine step. The private
  // ones (open, replies) are what the whole step costs beyond the parts timed here.
  struct Part {
    std::string name;
    std::vector<double> ns;
  };
  std::vector<Part> parts = {
      {"(empty timed region: steady_clock cost)", {}}, {"clock advance (timers due)", {}},
      {"tasks()->empty() (takeCommands)", {}},         {"worldModel().step()", {}},
      {"knowledge().changes() (KnowledgeCycle)", {}},  {"engine()->step()", {}}};
  {
    auto& a = *idle.agent;
    volatile std::uint64_t sink = 0;
    for (int r = 0; r < repetitions; ++r) {
      for (std::size_t i = 0; i < cycles; ++i) {
        auto t = SteadyClock::now();
        parts[0].ns.push_back(nsSince(t));
        t = SteadyClock::now();
        idle.clock->advance(kPeriod);
        parts[1].ns.push_back(nsSince(t));
        t = SteadyClock::now();
        const bool task = !a.tasks()->empty();
        parts[2].ns.push_back(nsSince(t));
        t = SteadyClock::now();
        a.worldModel().step();
        parts[3].ns.push_back(nsSince(t));
        t = SteadyClock::now();
        sink = sink + a.knowledge().changes();
        parts[4].ns.push_back(nsSince(t));
        t = SteadyClock::now();
        a.engine()->step();
        parts[5].ns.push_back(nsSince(t));
        if (task) {
          std::fprintf(stderr, "a task arrived: the agent is not idle\n");
          return 1;
        }
      }
    }
  }

  // ---- 3. the plugin's own behaviours; 4. the team channel bound -----------------------------
  ExampleAgent busy(dir.path(), "busy", false, false);
  ExampleAgent team(dir.path(), "team", true, true);
  BareEngine bareTeam(true);
  for (std::size_t i = 0; i < warmUp; ++i) {
    busy.clock->advance(kPeriod);
    busy.agent->step();
    team.clock->advance(kPeriod);
    team.agent->step();
    bareTeam.clock.advance(kPeriod);
    bareTeam.engine->step();
  }
  const std::uint64_t busyChanges = busy.agent->knowledge().changes();
  Samples agentBusy, agentTeam, engineTeam;
  for (int r = 0; r < repetitions; ++r) {
    agentBusy.run(cycles, advanceOf(*busy.clock), stepAgent(busy));
    agentTeam.run(cycles, advanceOf(*team.clock), stepAgent(team));
    engineTeam.run(cycles, advanceOf(bareTeam.clock), [&] { bareTeam.engine->step(); });
  }
  const double busyChangesPerCycle =
      static_cast<double>(busy.agent->knowledge().changes() - busyChanges) /
      static_cast<double>(cycles * static_cast<std::size_t>(repetitions));

  bench::Table table("agent_step");
  addPair(table, "agent idle, Agent::step", agentIdle, "bare Engine::step", engineBare);
  // Each timed region holds one steady_clock::now() pair: the sum is of the parts less that cost.
  const double clockCost = median(parts[0].ns);
  double partsSum = 0;
  json partsJson = json::array();
  for (const auto& p : parts) {
    const double m = median(p.ns);
    partsSum += p.name.starts_with("clock") || p.name.starts_with("(empty") ? 0 : m - clockCost;
    table.add({"part: " + p.name + " (median)", "", m, 0});
    partsJson.push_back({{"part", p.name},
                         {"median_ns", m},
                         {"mean_ns", mean(p.ns)},
                         {"p99_ns", percentile(p.ns, 0.99)}});
  }
  table.add({"parts summed, less now() each (median)", "agent idle iter. less now()", partsSum,
             agentIdle.iterationMedian() - clockCost});
  addPair(table, "agent, the plugin's Patrol/Carry", agentBusy, "bare Engine::step (stand-ins)",
          engineBare);
  addPair(table, "agent idle + team channel bound", agentTeam, "bare Engine::step + channel",
          engineTeam);
  const double ratio = agentIdle.median() / engineBare.median();
  table.goal("agent iteration / bare engine iteration, medians (x) <= 1.2", ratio <= 1.2, ratio);
  table.report(outDir);
  std::printf("the plugin's behaviours: %.3f knowledge-base changes per cycle\n",
              busyChangesPerCycle);

  // The details next to the table's JSON.
  json details = {{"cycles_per_repetition", cycles},
                  {"repetitions", repetitions},
                  {"period_ms", 1000.0 / 30.0},
                  {"states", agentStates},
                  {"agent_idle", toJson(agentIdle)},
                  {"bare_engine", toJson(engineBare)},
                  {"parts", partsJson},
                  {"agent_plugin_behaviours", toJson(agentBusy)},
                  {"agent_plugin_kb_changes_per_cycle", busyChangesPerCycle},
                  {"agent_team_channel", toJson(agentTeam)},
                  {"bare_engine_team_channel", toJson(engineTeam)},
                  {"ratio_median", ratio},
                  {"ratio_p99", agentIdle.p99() / engineBare.p99()}};
  std::ofstream(outDir / "agent_step.details.json") << details.dump(2) << "\n";
  std::printf("details written to %s\n", (outDir / "agent_step.details.json").c_str());
  return 0;
}

// Every path out of runAll() unwinds, so the temporary folder is removed.
int main(int argc, char** argv) {
  try {
    return runAll(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "agent_step: %s\n", e.what());
    return 1;
  }
}
