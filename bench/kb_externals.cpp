// Benchmark 1 of issue 3: externals scalability. A reachable/2 closure over N guarded edges;
// one update cycle flips 1 % of the externals, solves and reads the model. Peer: the naive way,
// a new clingo Control that adds, grounds and solves the current world from scratch.
//   build/bin/bench/kb_externals [OUTDIR]
// Goal: at N = 5000 a cycle takes at most 5 ms and at least 20 times less than the naive way.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <tuple>

#include "BenchTable.hpp"
#include "KbReachability.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

using namespace knowteam;

namespace {

volatile std::size_t sink = 0;

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// One incremental cycle and one naive cycle alternately, so that a busy machine slows both alike;
// medians of the cycles.
std::pair<double, double> measurePair(int n, std::size_t cycles) {
  bench::EdgeWorld world(n);
  bench::EdgeWorld naiveWorld(n);
  const auto edges = bench::edgeFacts(world.edges());
  kb::KnowledgeBase kb;
  kb.add("base", {}, edges + bench::kReachability);
  kb.ground("base");
  std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>> all;
  for (const auto& e : world.edges()) {
    all.emplace_back(bench::onAtom(e), Clingo::TruthValue::True);
  }
  kb.assignExternals(all);
  std::vector<double> incremental;
  std::vector<double> naive;
  for (std::size_t c = 0; c < cycles + 1; ++c) {
    const auto t0 = Clock::now();
    std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>> changes;
    for (auto i : world.flip()) {
      changes.emplace_back(bench::onAtom(world.edges()[i]),
                           world.on(i) ? Clingo::TruthValue::True : Clingo::TruthValue::False);
    }
    kb.assignExternals(changes);
    const auto result = kb.solve(1);
    sink = sink + result.models.at(0).symbols.size();
    const auto t1 = Clock::now();
    naiveWorld.flip();
    Clingo::Control control;
    control.add("base", {}, (edges + naiveWorld.onFacts() + bench::kReachabilityFacts).c_str());
    control.ground({{"base", {}}});
    auto handle = control.solve();
    for (const auto& m : handle) {
      sink = sink + m.symbols(Clingo::ShowType::Shown).size();
      break;
    }
    handle.get();
    const auto t2 = Clock::now();
    if (c >= 1) {
      incremental.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
      naive.push_back(std::chrono::duration<double, std::nano>(t2 - t1).count());
    }
  }
  return {median(incremental), median(naive)};
}

}  // namespace

int main(int argc, char** argv) {
  bench::Table table("kb_externals");
  for (int n : {100, 500, 1000, 1800, 5000, 10000}) {
    const std::size_t cycles = n <= 1000 ? 50 : 20;
    bench::Case c{"update cycle N=" + std::to_string(n) + " (KnowledgeBase, externals)",
                  "naive: new Control from scratch", 0, 0};
    std::tie(c.nsPerOp, c.peerNsPerOp) = measurePair(n, cycles);
    std::printf("N=%5d  cycle %8.3f ms  naive %8.3f ms  naive/cycle %6.1fx\n", n, c.nsPerOp / 1e6,
                c.peerNsPerOp / 1e6, c.peerNsPerOp / c.nsPerOp);
    table.add(c);
  }
  table.report(bench::outputDir(argc, argv));
  return 0;
}
