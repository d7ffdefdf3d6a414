// Cost of one engine iteration (step mode) with N running plans, each running one behaviour and
// guarded by one transition condition evaluated every iteration: 2N running nodes. Peer: a bare
// walk over the same number of nodes making the same virtual condition calls, which is the floor
// any rule book pays. Goal (issue 4): at 1000 running nodes an iteration takes at most 1 ms.
//   build/bin/bench_engine_tick [OUTDIR]
#include <memory>
#include <vector>

#include "BenchModel.hpp"
#include "BenchTable.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/engine/runtime/Engine.hpp"

using namespace knowteam;
using nlohmann::json;

namespace {

// Master with one state holding `n` uses of Sub; Sub's state runs Idle and has a transition
// guarded by IsSet("never"), which stays false.
std::unique_ptr<engine::model::Model> makeModel(int n) {
  json uses = json::array();
  for (int i = 0; i < n; ++i) {
    uses.push_back({{"id", 1000000 + i}, {"abstractPlan", 20}});
  }
  json doc = {
      {"format", "knowteam-plans"},
      {"version", 1},
      {"taskRepositories",
       {{{"id", 1}, {"name", "tasks"}, {"tasks", {{{"id", 2}, {"name", "T"}}}}}}},
      {"behaviours", {{{"id", 30}, {"name", "Idle"}, {"frequency", 30}}}},
      {"plans",
       {{{"id", 10},
         {"name", "Master"},
         {"masterPlan", true},
         {"entryPoints",
          {{{"id", 11}, {"task", 2}, {"state", 12}, {"minCardinality", 0}, {"maxCardinality", 1}}}},
         {"states", {{{"id", 12}, {"name", "S"}, {"confAbstractPlanWrappers", uses}}}}},
        {{"id", 20},
         {"name", "Sub"},
         {"entryPoints",
          {{{"id", 21}, {"task", 2}, {"state", 22}, {"minCardinality", 0}, {"maxCardinality", 1}}}},
         {"states",
          {{{"id", 22},
            {"name", "Work"},
            {"confAbstractPlanWrappers", {{{"id", 25}, {"abstractPlan", 30}}}},
            {"outTransitions", {26}}},
           {{"id", 23},
            {"name", "Finished"},
            {"type", "TerminalState"},
            {"success", true},
            {"inTransitions", {26}}}}},
         {"transitions",
          {{{"id", 26},
            {"inState", 22},
            {"outState", 23},
            {"preCondition", {{"id", 27}, {"name", "IsSet"}, {"conditionString", "never"}}}}}}}}}};
  return bench::loadModel(doc);
}

// The peer: nodes with a status and a condition behind a virtual call, walked depth-first.
struct Check {
  virtual ~Check() = default;
  virtual bool holds(int) const = 0;
};
struct Never final : Check {
  bool holds(int i) const override { return i < 0; }
};
struct Node {
  int status = 0;
  const Check* check = nullptr;
  std::vector<std::unique_ptr<Node>> children;
};
volatile long sink = 0;
long walk(const Node& n, int i) {
  long changes = n.check != nullptr && n.check->holds(i) ? 1 : 0;
  changes += n.status;
  for (const auto& c : n.children) {
    changes += walk(*c, i);
  }
  return changes;
}

}  // namespace

int main(int argc, char** argv) {
  bench::Table table("engine_tick");
  for (int n : {1, 10, 100, 1000}) {
    const auto model = makeModel(n);
    SimulatedClock clock;
    auto registry = engine::ImplementationRegistry::withStandardLibrary();
    engine::EngineOptions options;
    options.masterPlan = "Master";
    options.adaptPeriod = Duration::zero();
    engine::Engine eng(*model, registry, clock, options);
    eng.ruleLog().setListener({});
    eng.step();  // Init and Alloc build the tree
    eng.step();
    if (eng.snapshot().root->children.size() != static_cast<std::size_t>(n)) {
      std::fprintf(stderr, "tree has the wrong size\n");
      return 1;
    }
    const std::size_t iterations = n >= 1000 ? 200 : (n >= 100 ? 2000 : 20000);
    bench::Case c;
    c.name = "Engine::step, " + std::to_string(n) + " plans + " + std::to_string(n) +
             " behaviours (" + std::to_string(2 * n + 1) + " nodes)";
    c.peer = "bare tree walk, same nodes";
    c.nsPerOp = bench::measure(
        [&] {
          for (std::size_t i = 0; i < iterations; ++i) {
            eng.step();
            clock.advance(std::chrono::milliseconds(1));  // 1 kHz
          }
        },
        iterations);
    Never never;
    Node root;
    for (int i = 0; i < n; ++i) {
      auto plan = std::make_unique<Node>();
      plan->check = &never;
      plan->children.push_back(std::make_unique<Node>());
      root.children.push_back(std::move(plan));
    }
    c.peerNsPerOp = bench::measure(
        [&] {
          for (std::size_t i = 0; i < iterations; ++i) {
            sink = sink + walk(root, static_cast<int>(i));
          }
        },
        iterations);
    table.add(c);
  }
  table.report(bench::outputDir(argc, argv));
  return 0;
}
