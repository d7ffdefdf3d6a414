// Benchmark 1 of issue 3: externals scalability. A reachable/2 closure over N guarded edges;
// one update cycle flips 1 % of the externals, solves and reads the model. Peers in the same run:
// the naive way, a new clingo Control that adds, grounds and solves the current world from
// scratch; and the same cycle with raw clingo calls (clingo's own floor for it), also with the
// model not read, and so with clasp's fastest configuration for this program (frumpy), which
// bounds what any cycle through clingo can reach.
//   build/bin/bench/kb_externals [OUTDIR]
// Goal: at N = 5000 a cycle takes at most 5 ms and at least 20 times less than the naive way.
#include <cstdio>
#include <functional>

#include "BenchTable.hpp"
#include "KbReachability.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

using namespace knowteam;

namespace {

volatile std::size_t sink = 0;

struct Result {
  bench::Medians kb;
  bench::Medians raw;
  bench::Medians naive;
  bench::Medians solveOnly;        // raw clingo: assign and solve, the model not read
  bench::Medians solveOnlyFrumpy;  // the same with --configuration=frumpy
};

// Medians of each variant's cycles.
Result measure(int n, std::size_t cycles) {
  bench::EdgeWorld world(n);
  bench::EdgeWorld naiveWorld(n);
  const auto edges = bench::edgeFacts(world.edges());
  kb::KnowledgeBase kb;
  kb.add("base", {}, edges + bench::kReachability);
  kb.ground("base");
  bench::Changes all;
  for (const auto& e : world.edges()) {
    all.emplace_back(bench::onAtom(e), Clingo::TruthValue::True);
  }
  kb.assignExternals(all);
  bench::RawCycle raw(n);
  bench::RawCycle solveOnly(n);
  bench::RawCycle solveOnlyFrumpy(n, {"--configuration=frumpy"});

  const auto kbCycle = [&] {
    const auto result = kb.assignAndSolve(bench::flipChanges(world), 1);
    sink = sink + result.models.at(0).symbols.size();
  };
  const auto rawCycle = [&] { sink = sink + raw.cycle(); };
  const auto solveOnlyCycle = [&] { sink = sink + solveOnly.cycle(false); };
  const auto solveOnlyFrumpyCycle = [&] { sink = sink + solveOnlyFrumpy.cycle(false); };
  const auto naiveCycle = [&] {
    naiveWorld.flip();
    Clingo::Control control;
    control.add("base", {}, (edges + naiveWorld.onFacts() + bench::kReachabilityFacts).c_str());
    control.ground({{"base", {}}});
    auto handle = control.solve();
    for (const auto& m : handle) {
      const auto symbols = m.symbols(Clingo::ShowType::Shown);
      sink = sink + symbols.size();
      break;
    }
    handle.get();
  };
  // Blocks of cycles of each variant in turn (rotating which goes first), so that a busy machine
  // slows all alike. The first cycle of a block is not counted: it follows another variant's
  // cycles (a naive cycle allocates and frees a whole new Control), so it measures the caches
  // refilling rather than the variant's own update cycle.
  constexpr std::size_t kBlock = 6;
  const std::vector<std::function<void()>> variants = {kbCycle, rawCycle, solveOnlyCycle,
                                                       naiveCycle, solveOnlyFrumpyCycle};
  std::vector<std::vector<bench::Sample>> samples(variants.size());
  for (std::size_t done = 0, round = 0; done < cycles; done += kBlock - 1, ++round) {
    for (std::size_t k = 0; k < variants.size(); ++k) {
      const std::size_t v = (round + k) % variants.size();
      for (std::size_t c = 0; c < kBlock; ++c) {
        const auto sample = bench::timed(variants[v]);
        if (c > 0) {
          samples[v].push_back(sample);
        }
      }
    }
  }
  return {bench::medians(samples[0]), bench::medians(samples[1]), bench::medians(samples[3]),
          bench::medians(samples[2]), bench::medians(samples[4])};
}

}  // namespace

int main(int argc, char** argv) {
  bench::Table table("kb_externals");
  // raw: the same cycle with raw clingo calls; solve: raw clingo without reading the model.
  std::printf("%6s | %37s | %37s | %18s\n", "", "wall clock (median)", "process CPU (median)",
              "naive / KB");
  std::printf("%6s | %8s %8s %8s %10s | %8s %8s %8s %10s | %8s %9s\n", "N", "KB", "raw", "solve",
              "naive", "KB", "raw", "solve", "naive", "wall", "CPU");
  for (int n : {100, 500, 1000, 1800, 5000, 10000}) {
    const std::size_t cycles = n <= 1000 ? 60 : n == 5000 ? 40 : 20;
    const auto r = measure(n, cycles);
    std::printf(
        "%6d | %8.3f %8.3f %8.3f %10.3f | %8.3f %8.3f %8.3f %10.3f | %7.1fx %8.1fx   (ms)\n", n,
        r.kb.wallNs / 1e6, r.raw.wallNs / 1e6, r.solveOnly.wallNs / 1e6, r.naive.wallNs / 1e6,
        r.kb.cpuNs / 1e6, r.raw.cpuNs / 1e6, r.solveOnly.cpuNs / 1e6, r.naive.cpuNs / 1e6,
        r.naive.wallNs / r.kb.wallNs, r.naive.cpuNs / r.kb.cpuNs);
    const auto name = [n](const char* what) {
      return "cycle N=" + std::to_string(n) + " KnowledgeBase, " + what;
    };
    table.add({name("wall"), "naive: new Control from scratch", r.kb.wallNs, r.naive.wallNs});
    table.add({name("wall"), "raw clingo calls", r.kb.wallNs, r.raw.wallNs});
    table.add({name("CPU"), "naive: new Control from scratch", r.kb.cpuNs, r.naive.cpuNs});
    table.add({name("CPU"), "raw clingo calls", r.kb.cpuNs, r.raw.cpuNs});
    table.add({"cycle N=" + std::to_string(n) + " raw clingo, model not read, CPU",
               "naive: new Control from scratch", r.solveOnly.cpuNs, r.naive.cpuNs});
    table.add({"cycle N=" + std::to_string(n) + " same, frumpy, CPU",
               "naive: new Control from scratch", r.solveOnlyFrumpy.cpuNs, r.naive.cpuNs});
    if (n == 5000) {
      table.goal("at N = 5000 a cycle takes at most 5 ms (wall, median, ms)", r.kb.wallNs <= 5e6,
                 r.kb.wallNs / 1e6);
      // CPU time: on a loaded machine the naive cycles' wall clock grows with the waits for a
      // core, which makes the ratio look better than it is.
      table.goal("at N = 5000 at least 20 times less than the naive way (CPU, ratio)",
                 r.naive.cpuNs >= 20 * r.kb.cpuNs, r.naive.cpuNs / r.kb.cpuNs);
      table.goal("  clingo's floor: solving alone, frumpy, against naive (CPU, ratio)",
                 r.naive.cpuNs >= 20 * r.solveOnlyFrumpy.cpuNs,
                 r.naive.cpuNs / r.solveOnlyFrumpy.cpuNs);
    }
  }
  table.report(bench::outputDir(argc, argv));
  return 0;
}
