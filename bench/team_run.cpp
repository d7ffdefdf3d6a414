// A team of N engines in one process at 30 Hz (TeamHarness: one SimulatedClock, the in-process
// team network): the CPU time a simulated second costs, so "fraction of one core at 30 Hz", and
// messages per second. Plans: Master -> S(Work); Work has 10 tasks (at least 1, at most 20 agents
// each) running Idle. The team first settles (3 s), then 10 simulated seconds are measured.
// Peer in the same run: the same N engines each alone (no team channel, minimum cardinalities
// 0), i.e. what the engines cost without a team. Goal (issue 5): 100 agents use at most one core.
//   build/bin/bench/team_run [OUTDIR] [AGENTS]
#include <cstdio>
#include <map>
#include <sys/resource.h>

#include "BenchModel.hpp"
#include "BenchTable.hpp"
#include "knowteam/engine/runtime/StandardLibrary.hpp"
#include "knowteam/engine/team/TeamHarness.hpp"

using namespace knowteam;
using namespace knowteam::engine;
using nlohmann::json;

namespace {

constexpr int kTasks = 10;

std::unique_ptr<model::Model> makeModel(int minCardinality) {
  json tasks = json::array({{{"id", 2}, {"name", "T"}}});
  json eps = json::array();
  json states = json::array();
  json priorities = json::object();
  for (int t = 0; t < kTasks; ++t) {
    tasks.push_back({{"id", 100 + t}, {"name", "Task" + std::to_string(t)}});
    eps.push_back({{"id", 200 + t},
                   {"task", 100 + t},
                   {"state", 300 + t},
                   {"minCardinality", minCardinality},
                   {"maxCardinality", 20}});
    states.push_back({{"id", 300 + t},
                      {"name", "Do" + std::to_string(t)},
                      {"confAbstractPlanWrappers", {{{"id", 400 + t}, {"abstractPlan", 30}}}}});
    priorities[std::to_string(100 + t)] = 1.0 - 0.05 * t;
  }
  json doc = {{"format", "knowteam-plans"},
              {"version", 1},
              {"taskRepositories", {{{"id", 1}, {"name", "tasks"}, {"tasks", tasks}}}},
              {"roleSets",
               {{{"id", 90},
                 {"name", "roles"},
                 {"defaultPriority", 0.5},
                 {"defaultRoleSet", true},
                 {"roles", {{{"id", 91}, {"name", "Robot"}, {"taskPriorities", priorities}}}}}}},
              {"behaviours", {{{"id", 30}, {"name", "Idle"}, {"frequency", 30}}}},
              {"plans",
               {{{"id", 10},
                 {"name", "Master"},
                 {"masterPlan", true},
                 {"entryPoints",
                  {{{"id", 11},
                    {"task", 2},
                    {"state", 12},
                    {"minCardinality", 0},
                    {"maxCardinality", 1000}}}},
                 {"states",
                  {{{"id", 12},
                    {"name", "S"},
                    {"confAbstractPlanWrappers", {{{"id", 13}, {"abstractPlan", 20}}}}}}}},
                {{"id", 20}, {"name", "Work"}, {"entryPoints", eps}, {"states", states}}}}};
  return bench::loadModel(doc);
}

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

struct Run {
  double cpuPerSimulatedSecond = 0;
  double messagesPerSecond = 0;
  double copiesPerSecond = 0;
  std::size_t withTask = 0;
  bool valid = false;
};

Run run(int agents, bool team) {
  using namespace std::chrono_literals;
  const auto model = makeModel(team ? 1 : 0);
  const auto registry = ImplementationRegistry::withStandardLibrary();
  EngineOptions options;
  options.masterPlan = "Master";
  SimulatedClock soloClock;
  TeamHarness harness(*model, registry, 1);
  std::vector<std::unique_ptr<Engine>> solo;
  for (int i = 1; i <= agents; ++i) {
    if (team) {
      harness.add(AgentId(static_cast<std::uint64_t>(i)), options);
    } else {
      auto o = options;
      o.agent = AgentId(static_cast<std::uint64_t>(i));
      solo.push_back(std::make_unique<Engine>(*model, registry, soloClock, o));
    }
  }
  const auto stepAll = [&] {
    if (team) {
      harness.step();
    } else {
      for (auto& e : solo) {
        e->step();
      }
      soloClock.advance(harness.period());
    }
  };
  for (int i = 0; i < 90; ++i) {  // 3 s to settle
    stepAll();
  }
  const auto before = harness.network().stats();
  const double start = cpuSeconds();
  constexpr int kSteps = 300;  // 10 s at 30 Hz
  for (int i = 0; i < kSteps; ++i) {
    stepAll();
  }
  Run r;
  const double simulated = kSteps / 30.0;
  r.cpuPerSimulatedSecond = (cpuSeconds() - start) / simulated;
  const auto after = harness.network().stats();
  r.messagesPerSecond = static_cast<double>(after.sent - before.sent) / simulated;
  r.copiesPerSecond = static_cast<double>(after.delivered - before.delivered) / simulated;
  if (team) {
    std::map<std::string, int> count;
    for (const auto& [id, task] : harness.tasksIn("Work")) {
      ++count[task];
      ++r.withTask;
    }
    r.valid = count.size() == kTasks;
    for (const auto& [task, n] : count) {
      r.valid = r.valid && n >= 1 && n <= 20;
    }
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const int big = argc > 2 ? std::atoi(argv[2]) : 100;
  bench::Table table("team_run");
  std::printf("%-22s %14s %14s %16s %10s %8s\n", "case", "core at 30 Hz", "solo core",
              "messages/s sent", "delivered/s", "valid");
  for (const int agents : {10, 50, big}) {
    const auto t = run(agents, true);
    const auto s = run(agents, false);
    const std::string name = std::to_string(agents) + " engines";
    std::printf("%-22s %13.1f%% %13.1f%% %16.0f %10.0f %8s\n", name.c_str(),
                100 * t.cpuPerSimulatedSecond, 100 * s.cpuPerSimulatedSecond, t.messagesPerSecond,
                t.copiesPerSecond, t.valid ? "yes" : "no");
    // ns of CPU per simulated second, team vs alone.
    table.add({name + ", CPU ns per simulated s", "the same engines alone",
               t.cpuPerSimulatedSecond * 1e9, s.cpuPerSimulatedSecond * 1e9});
  }
  table.report(bench::outputDir(argc, argv));
  return 0;
}
