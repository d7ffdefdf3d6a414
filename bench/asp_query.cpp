// ASP query latency (issue 6): the same query through a behaviour of a running engine
// (BehaviourContext::solve: the engine composes the problem from CleanUp, the Transport plantype
// and TransportHeavy, thesis Figure 3.10, and calls the registered AspSolver), through the ASP
// solver alone (AspSolver::getSolution on the hand-composed problem; with its query kept between
// calls, the default, and without) and as a direct extension query on the knowledge base (extend
// the same rules, solve, read the answer, unregister), interleaved run by run so that all see the
// same machine. Median and p95 over RUNS calls; the ratios of the medians in the same run.
//   build/bin/bench/asp_query [OUTDIR] [RUNS] [OBJECTS]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "BenchModel.hpp"
#include "BenchTable.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/engine/runtime/Engine.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/solvers/asp/AspCondition.hpp"
#include "knowteam/solvers/asp/AspSolver.hpp"

using namespace knowteam;
using nlohmann::json;
using Steady = std::chrono::steady_clock;

namespace {

std::size_t weightOf(std::size_t object) {
  return 1 + (object * 7) % 50;
}

std::size_t heaviestWithHandle(std::size_t objects) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < objects; i += 3) {
    out = std::max(out, weightOf(i));
  }
  return out;
}

// OBJECTS objects with weights; every third has a handle.
void loadWorld(kb::KnowledgeBase& kb, std::size_t objects) {
  std::string program;
  for (std::size_t i = 0; i < objects; ++i) {
    const auto o = "o" + std::to_string(i);
    program += "object(" + o + "). weight(" + o + "," + std::to_string(weightOf(i)) + "). ";
    if (i % 3 == 0) {
      program += "#external hasHandle(" + o + "). ";
    }
  }
  kb.add("base", {}, program, "world.lp");
  kb.ground("base");
  std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>> handles;
  for (std::size_t i = 0; i < objects; i += 3) {
    handles.emplace_back(
        Clingo::Function("hasHandle", {Clingo::Id(("o" + std::to_string(i)).c_str())}),
        Clingo::TruthValue::True);
  }
  kb.assignExternals(handles);
  kb.solve();
}

// The texts of the three conditions, as the plans and the hand-composed problem carry them.
const char* const kObjects = "object(X)";
const char* const kLight = "weight(Y,W), W < 100";
const char* heavyText(bool optimise) {
  return optimise ? "hasHandle(XHeavy)\n#maximize { W,XHeavy : weight(XHeavy,W) }."
                  : "hasHandle(XHeavy)";
}

// The composed problem of Figure 3.10 for X_Heavy: CleanUp, the Transport plantype, TransportHeavy.
struct TransportProblem {
  explicit TransportProblem(engine::Solver& solver, bool optimise) {
    engine::VariableDescription d;
    d.index = 0;
    d.name = "X";
    problem.variables.push_back(solver.createVariable(d));
    auto* x = problem.variables.back().get();
    const std::vector<std::pair<std::string, std::string>> texts{
        {"X", kObjects}, {"Y", kLight}, {"XHeavy", heavyText(optimise)}};
    for (const auto& [name, text] : texts) {
      auto& c = conditions.emplace_back();
      c.name = "condition on " + name;
      c.pluginName = "ASP";
      c.conditionString = text;
    }
    for (std::size_t i = 0; i < texts.size(); ++i) {
      auto& part = problem.parts.emplace_back();
      part.condition = &conditions[i];
      part.origin = conditions[i].name;
      part.variables = {x};
      part.names.emplace(texts[i].first, x);
    }
    problem.queried = {x};
  }
  std::vector<engine::model::Condition> conditions;
  engine::ConstraintProblem problem;
};

json aspCondition(long id, const std::string& name, const std::string& text, long variable) {
  return {{"id", id},
          {"name", name},
          {"conditionString", text},
          {"pluginName", "ASP"},
          {"variables", json::array({variable})}};
}

// CleanUp (X, runtime "object(X)") -> state Carry: plantype Transport (Y) -> TransportHeavy
// (XHeavy, pre "weight(XHeavy,W), W < 100", runtime "hasHandle(XHeavy)") -> behaviour Pick.
std::unique_ptr<engine::model::Model> transportModel(bool optimise) {
  const auto entry = [](long id, long state) {
    return json{
        {"id", id}, {"task", 2}, {"state", state}, {"minCardinality", 0}, {"maxCardinality", 1}};
  };
  const auto binding = [](long id, long variable, long sub, long subVariable) {
    return json{{"id", id}, {"variable", variable}, {"subPlan", sub}, {"subVariable", subVariable}};
  };
  std::string light = kLight;
  light.replace(light.find('Y'), 1, "XHeavy");
  json doc = {{"format", "knowteam-plans"},
              {"version", 1},
              {"taskRepositories",
               {{{"id", 1}, {"name", "tasks"}, {"tasks", {{{"id", 2}, {"name", "T"}}}}}}},
              {"behaviours", {{{"id", 50}, {"name", "Pick"}, {"frequency", 10}}}},
              {"planTypes",
               {{{"id", 30},
                 {"name", "Transport"},
                 {"variables", {{{"id", 31}, {"name", "Y"}}}},
                 {"annotatedPlans", {{{"id", 32}, {"plan", 20}}}},
                 {"variableBindings", {binding(33, 31, 20, 21)}}}}},
              {"plans",
               {{{"id", 10},
                 {"name", "CleanUp"},
                 {"masterPlan", true},
                 {"variables", {{{"id", 11}, {"name", "X"}}}},
                 {"runtimeCondition", aspCondition(12, "Objects", kObjects, 11)},
                 {"entryPoints", {entry(13, 14)}},
                 {"states",
                  {{{"id", 14},
                    {"name", "Carry"},
                    {"confAbstractPlanWrappers", {{{"id", 15}, {"abstractPlan", 30}}}},
                    {"variableBindings", {binding(16, 11, 30, 31)}}}}}},
                {{"id", 20},
                 {"name", "TransportHeavy"},
                 {"variables", {{{"id", 21}, {"name", "XHeavy"}}}},
                 {"preCondition", aspCondition(22, "Light", light, 21)},
                 {"runtimeCondition", aspCondition(23, "HasHandle", heavyText(optimise), 21)},
                 {"entryPoints", {entry(24, 25)}},
                 {"states",
                  {{{"id", 25},
                    {"name", "Lift"},
                    {"confAbstractPlanWrappers", {{{"id", 26}, {"abstractPlan", 50}}}}}}}}}}};
  return bench::loadModel(doc);
}

// Times BehaviourContext::solve at each run.
class Pick final : public engine::Behaviour {
 public:
  Pick(std::vector<double>* ns, std::string* last) : ns_(ns), last_(last) {}
  void run(engine::BehaviourContext& context) override {
    const auto start = Steady::now();
    const auto result = context.solve({"asp", {"XHeavy"}});
    ns_->push_back(std::chrono::duration<double, std::nano>(Steady::now() - start).count());
    *last_ = result.found ? result.symbol("XHeavy").value_or("?") : "-";
  }

 private:
  std::vector<double>* ns_;
  std::string* last_;
};

struct Latency {
  double median = 0;
  double p95 = 0;
};

Latency latencyOf(std::vector<double> ns) {
  std::sort(ns.begin(), ns.end());
  const auto at = [&](double q) {
    return ns[std::min(ns.size() - 1,
                       static_cast<std::size_t>(q * static_cast<double>(ns.size())))];
  };
  return {at(0.5), at(0.95)};
}

double timeOne(const std::function<void()>& body) {
  const auto start = Steady::now();
  body();
  return std::chrono::duration<double, std::nano>(Steady::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t runs = argc > 2 ? std::stoul(argv[2]) : 1000;
  const std::size_t objects = argc > 3 ? std::stoul(argv[3]) : 300;
  kb::KnowledgeBase kb;
  loadWorld(kb, objects);
  solvers::asp::AspSolver solver(kb);  // keeps the composed query between calls (the default)
  solvers::asp::AspSolver uncached(kb, solvers::asp::AspSolverOptions{.cachedQueries = 0});

  bench::Table table("asp_query");
  nlohmann::json out = {{"runs", runs}, {"objects", objects}, {"cases", nlohmann::json::array()}};
  std::printf("%-40s %12s %12s   %-30s %12s %12s %7s\n", "case", "median us", "p95 us", "peer",
              "median us", "p95 us", "ratio");
  const auto row = [&](const std::string& name, const Latency& a, const std::string& peer,
                       const Latency& b, const std::string& chosen) {
    std::printf("%-40s %12.1f %12.1f   %-30s %12.1f %12.1f %7.2f\n", name.c_str(), a.median / 1000,
                a.p95 / 1000, peer.c_str(), b.median / 1000, b.p95 / 1000, a.median / b.median);
    table.add({name, peer, a.median, b.median});
    out["cases"].push_back({{"name", name},
                            {"median_ns", a.median},
                            {"p95_ns", a.p95},
                            {"peer", peer},
                            {"peer_median_ns", b.median},
                            {"peer_p95_ns", b.p95},
                            {"chosen", chosen}});
  };
  for (const bool optimise : {false, true}) {
    TransportProblem transport(solver, optimise);
    const auto rules = solvers::asp::AspSolver::queryProgram(transport.problem);
    const auto templates = kb::FilterQuery::parse("knowteam_chosen(wildcard)");
    kb::SolveOptions options;
    options.models = 1;
    options.optimalOnly = optimise;
    std::string lastSolver;
    std::string lastUncached;
    std::string lastDirect;
    std::string lastEngine;
    const auto viaSolver = [&] {
      const auto s = solver.getSolution(transport.problem);
      lastSolver = s.found ? s.values[0]->toString() : "-";
    };
    const auto viaUncached = [&] {
      const auto s = uncached.getSolution(transport.problem);
      lastUncached = s.found ? s.values[0]->toString() : "-";
    };
    const auto direct = [&] {
      const auto id = kb.extend(rules, templates);
      kb.solve(options);
      const auto answer = kb.extensionAnswer(id);
      lastDirect = answer.inSome.empty() ? "-" : answer.inSome.front().arguments()[0].to_string();
      kb.unregister(id);
    };

    // The engine: its ASP conditions on the same knowledge base, Pick timing each query.
    std::vector<double> engineNs;
    const auto model = transportModel(optimise);
    auto registry = engine::ImplementationRegistry::withStandardLibrary();
    registry.addBehaviour("Pick", [&] { return std::make_unique<Pick>(&engineNs, &lastEngine); });
    solvers::asp::registerAspConditions(registry, *model, kb);
    SimulatedClock clock;
    engine::EngineOptions engineOptions;
    engineOptions.masterPlan = "CleanUp";
    engine::Engine eng(*model, registry, clock, engineOptions);
    eng.ruleLog().setListener({});
    eng.registerSolver("asp", std::make_shared<solvers::asp::AspSolver>(kb));
    kb.solve();  // the ASP conditions answer from the first solve after they are registered
    // One more query of the behaviour: steps the engine until Pick has run again (bounded).
    const auto viaEngine = [&] {
      const auto before = engineNs.size();
      for (int i = 0; i < 10 && engineNs.size() == before; ++i) {
        eng.step();
        clock.advance(std::chrono::milliseconds(100));
      }
      if (engineNs.size() == before) {
        std::fprintf(stderr, "the behaviour did not run: is TransportHeavy running?\n");
        std::exit(1);
      }
    };

    for (int i = 0; i < 20; ++i) {  // warm-up
      viaSolver();
      viaUncached();
      direct();
      viaEngine();
    }
    engineNs.clear();
    std::vector<double> solverNs;
    std::vector<double> uncachedNs;
    std::vector<double> directNs;
    for (std::size_t i = 0; i < runs; ++i) {
      solverNs.push_back(timeOne(viaSolver));
      // Alternately first: the knowledge base compacts after every 256 removed queries, inside
      // one of the two unregister calls, and would otherwise always hit the same path.
      if (i % 2 == 0) {
        uncachedNs.push_back(timeOne(viaUncached));
        directNs.push_back(timeOne(direct));
      } else {
        directNs.push_back(timeOne(direct));
        uncachedNs.push_back(timeOne(viaUncached));
      }
      viaEngine();
    }
    // Every path must pick an object with a handle, with optimisation one of the heaviest (which
    // tuple clingo picks among equals is its choice).
    const auto valid = [&](const std::string& chosen) {
      if (chosen.size() < 2 || chosen[0] != 'o') {
        return false;
      }
      const auto i = std::stoul(chosen.substr(1));
      return i % 3 == 0 && (!optimise || weightOf(i) == heaviestWithHandle(objects));
    };
    if (!valid(lastSolver) || !valid(lastUncached) || !valid(lastDirect) || !valid(lastEngine)) {
      std::fprintf(stderr, "a path chose wrongly: solver %s, uncached %s, direct %s, engine %s\n",
                   lastSolver.c_str(), lastUncached.c_str(), lastDirect.c_str(),
                   lastEngine.c_str());
      return 1;
    }
    const auto s = latencyOf(solverNs);
    const auto u = latencyOf(uncachedNs);
    const auto d = latencyOf(directNs);
    const auto e = latencyOf(engineNs);
    const std::string suffix = optimise ? ", #maximize" : "";
    const std::string peer = "kb extension query" + suffix;
    row("BehaviourContext::solve" + suffix, e, peer, d, lastEngine);
    row("AspSolver::getSolution" + suffix, s, peer, d, lastSolver);
    row("AspSolver::getSolution, no cache" + suffix, u, peer, d, lastUncached);
    row("BehaviourContext::solve" + suffix, e, "AspSolver::getSolution" + suffix, s, lastEngine);
  }
  table.report(bench::outputDir(argc, argv));
  const auto file = bench::outputDir(argc, argv) / "asp_query_latency.json";
  std::ofstream(file) << out.dump(2) << "\n";
  std::printf("latencies written to %s\n", file.c_str());
  return 0;
}
