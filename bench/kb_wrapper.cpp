// Benchmark 2 of issue 3: the cost of the KnowledgeBase wrapper (worker thread, bookkeeping,
// snapshot) over raw clingo calls, on the update cycle of kb_externals (flip 1 % of the
// externals, solve, read the model).
//   build/bin/bench/kb_wrapper [OUTDIR]
// Goal: the wrapper costs at most 10 % more.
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

std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>> changes(bench::EdgeWorld& world) {
  std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>> out;
  for (auto i : world.flip()) {
    out.emplace_back(bench::onAtom(world.edges()[i]),
                     world.on(i) ? Clingo::TruthValue::True : Clingo::TruthValue::False);
  }
  return out;
}

// The median cycle of each.
std::pair<double, double> measurePair(int n, std::size_t cycles) {
  bench::EdgeWorld wrappedWorld(n);
  bench::EdgeWorld rawWorld(n);
  const auto program = bench::edgeFacts(wrappedWorld.edges()) + bench::kReachability;

  kb::KnowledgeBase kb;
  kb.add("base", {}, program);
  kb.ground("base");
  Clingo::Control control;
  control.add("base", {}, program.c_str());
  control.ground({{"base", {}}});
  for (const auto& e : wrappedWorld.edges()) {
    kb.assignExternal(bench::onAtom(e), Clingo::TruthValue::True);
    control.assign_external(bench::onAtom(e), Clingo::TruthValue::True);
  }
  // Blocks of cycles, alternately, so that load on the machine hits both alike; the first cycle of
  // each block warms the caches up for that variant and is not counted.
  constexpr std::size_t kBlock = 6;
  std::vector<double> wrapped;
  std::vector<double> raw;
  for (std::size_t done = 0; done < cycles; done += kBlock - 1) {
    for (std::size_t c = 0; c < kBlock; ++c) {
      const auto t0 = Clock::now();
      kb.assignExternals(changes(wrappedWorld));
      const auto result = kb.solve(1);
      sink = sink + result.models.at(0).symbols.size();
      if (c > 0) {
        wrapped.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count());
      }
    }
    for (std::size_t c = 0; c < kBlock; ++c) {
      const auto t0 = Clock::now();
      for (const auto& [atom, value] : changes(rawWorld)) {
        control.assign_external(atom, value);
      }
      auto handle = control.solve();
      std::vector<Clingo::Symbol> symbols;
      for (const auto& m : handle) {
        const auto shown = m.symbols(Clingo::ShowType::Shown);
        symbols.assign(shown.begin(), shown.end());
        break;
      }
      handle.get();
      sink = sink + symbols.size();
      if (c > 0) {
        raw.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count());
      }
    }
  }
  return {median(wrapped), median(raw)};
}

}  // namespace

int main(int argc, char** argv) {
  bench::Table table("kb_wrapper");
  for (int n : {100, 1000, 5000}) {
    const std::size_t cycles = n <= 1000 ? 200 : 50;
    bench::Case c{"update cycle N=" + std::to_string(n) + " through KnowledgeBase",
                  "raw clingo Control calls", 0, 0};
    std::tie(c.nsPerOp, c.peerNsPerOp) = measurePair(n, cycles);
    std::printf("N=%5d  wrapper %8.3f ms  raw %8.3f ms  overhead %+5.1f %%\n", n, c.nsPerOp / 1e6,
                c.peerNsPerOp / 1e6, (c.nsPerOp / c.peerNsPerOp - 1) * 100);
    table.add(c);
  }
  table.report(bench::outputDir(argc, argv));
  return 0;
}
