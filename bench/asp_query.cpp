// ASP query latency (issue 6): the same query through the ASP solver (AspSolver::getSolution on a
// composed problem of three parts, as the engine hands it over) and as a direct extension query
// on the knowledge base (extend the same rules, solve, read the answer, unregister), interleaved
// run by run so that both see the same machine. Median and p95 over RUNS calls; the ratio of the
// medians in the same run.
//   build/bin/bench/asp_query [OUTDIR] [RUNS] [OBJECTS]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "BenchTable.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/solvers/asp/AspSolver.hpp"

using namespace knowteam;
using Clock = std::chrono::steady_clock;

namespace {

// OBJECTS objects with weights; every third has a handle.
void loadWorld(kb::KnowledgeBase& kb, std::size_t objects) {
  std::string program;
  for (std::size_t i = 0; i < objects; ++i) {
    const auto o = "o" + std::to_string(i);
    program += "object(" + o + "). weight(" + o + "," + std::to_string(1 + (i * 7) % 50) + "). ";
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

// The composed problem of Figure 3.10 for X_Heavy: CleanUp, the Transport plantype, TransportHeavy.
struct TransportProblem {
  explicit TransportProblem(engine::Solver& solver, bool optimise) {
    engine::VariableDescription d;
    d.index = 0;
    d.name = "X";
    problem.variables.push_back(solver.createVariable(d));
    auto* x = problem.variables.back().get();
    const std::vector<std::pair<std::string, std::string>> texts{
        {"X", "object(X)"},
        {"Y", "weight(Y,W), W < 100"},
        {"XHeavy", optimise ? "hasHandle(XHeavy)\n#maximize { W,XHeavy : weight(XHeavy,W) }."
                            : "hasHandle(XHeavy)"}};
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
  const auto start = Clock::now();
  body();
  return std::chrono::duration<double, std::nano>(Clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t runs = argc > 2 ? std::stoul(argv[2]) : 1000;
  const std::size_t objects = argc > 3 ? std::stoul(argv[3]) : 300;
  kb::KnowledgeBase kb;
  loadWorld(kb, objects);
  solvers::asp::AspSolver solver(kb);

  bench::Table table("asp_query");
  nlohmann::json out = {{"runs", runs}, {"objects", objects}, {"cases", nlohmann::json::array()}};
  std::printf("%-34s %12s %12s   %-26s %12s %12s %7s\n", "case", "median us", "p95 us", "peer",
              "median us", "p95 us", "ratio");
  for (const bool optimise : {false, true}) {
    TransportProblem transport(solver, optimise);
    const auto rules = solvers::asp::AspSolver::queryProgram(transport.problem);
    const auto templates = kb::FilterQuery::parse("knowteam_chosen(wildcard)");
    kb::SolveOptions options;
    options.models = 1;
    options.optimalOnly = optimise;
    std::string lastSolver;
    std::string lastDirect;
    const auto viaSolver = [&] {
      const auto s = solver.getSolution(transport.problem);
      lastSolver = s.found ? s.values[0]->toString() : "-";
    };
    const auto direct = [&] {
      const auto id = kb.extend(rules, templates);
      kb.solve(options);
      const auto answer = kb.extensionAnswer(id);
      lastDirect = answer.inSome.empty() ? "-" : answer.inSome.front().arguments()[0].to_string();
      kb.unregister(id);
    };
    for (int i = 0; i < 20; ++i) {  // warm-up
      viaSolver();
      direct();
    }
    std::vector<double> solverNs;
    std::vector<double> directNs;
    for (std::size_t i = 0; i < runs; ++i) {
      solverNs.push_back(timeOne(viaSolver));
      directNs.push_back(timeOne(direct));
    }
    if (lastSolver != lastDirect) {
      std::fprintf(stderr, "the two paths disagree: %s vs %s\n", lastSolver.c_str(),
                   lastDirect.c_str());
      return 1;
    }
    const auto s = latencyOf(solverNs);
    const auto d = latencyOf(directNs);
    const std::string name =
        optimise ? "AspSolver::getSolution, #maximize" : "AspSolver::getSolution";
    const std::string peer = optimise ? "kb extension query, #maximize" : "kb extension query";
    std::printf("%-34s %12.1f %12.1f   %-26s %12.1f %12.1f %7.2f\n", name.c_str(), s.median / 1000,
                s.p95 / 1000, peer.c_str(), d.median / 1000, d.p95 / 1000, s.median / d.median);
    table.add({name, peer, s.median, d.median});
    out["cases"].push_back({{"name", name},
                            {"median_ns", s.median},
                            {"p95_ns", s.p95},
                            {"peer", peer},
                            {"peer_median_ns", d.median},
                            {"peer_p95_ns", d.p95},
                            {"chosen", lastSolver}});
  }
  table.report(bench::outputDir(argc, argv));
  const auto file = bench::outputDir(argc, argv) / "asp_query_latency.json";
  std::ofstream(file) << out.dump(2) << "\n";
  std::printf("latencies written to %s\n", file.c_str());
  return 0;
}
