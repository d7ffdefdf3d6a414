// Benchmark 2 of issue 3: the cost of the KnowledgeBase wrapper (worker thread, bookkeeping,
// snapshot) over raw clingo calls, on the update cycle of kb_externals (flip 1 % of the
// externals, solve, read the model). The raw peer looks the externals' literals up once, as a
// user who knows clingo would (bench::RawCycle). The knowledge base runs the cycle three ways:
// assignExternals + solve (two calls to its worker thread), assignAndSolve (one), and
// assignAndSolve on knowledge bases whose hand-offs spin only 50 µs (the earlier default) or
// never (handOffSpin 0).
//   build/bin/bench/kb_wrapper [OUTDIR]
// Goal: the wrapper costs at most 10 % more.
#include <array>
#include <cstdio>

#include "BenchTable.hpp"
#include "KbReachability.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

using namespace knowteam;

namespace {

volatile std::size_t sink = 0;

struct Wrapped {
  explicit Wrapped(int n, kb::KnowledgeBaseOptions options = {})
      : world(n), kb(std::move(options)) {
    kb.add("base", {}, bench::edgeFacts(world.edges()) + bench::kReachability);
    kb.ground("base");
    bench::Changes all;
    for (const auto& e : world.edges()) {
      all.emplace_back(bench::onAtom(e), Clingo::TruthValue::True);
    }
    kb.assignExternals(all);
  }
  bench::EdgeWorld world;
  kb::KnowledgeBase kb;
};

struct Result {
  bench::Medians twoCalls;
  bench::Medians oneCall;
  bench::Medians raw;
  bench::Medians oneCallBlocking;   // assignAndSolve with handOffSpin 0
  bench::Medians oneCallShortSpin;  // assignAndSolve with handOffSpin 50 µs
};

Result measure(int n, std::size_t cycles) {
  Wrapped two(n);
  Wrapped one(n);
  kb::KnowledgeBaseOptions blocking;
  blocking.handOffSpin = std::chrono::microseconds(0);
  Wrapped oneBlocking(n, blocking);
  kb::KnowledgeBaseOptions shortSpin;
  shortSpin.handOffSpin = std::chrono::microseconds(50);
  Wrapped oneShortSpin(n, shortSpin);
  bench::RawCycle raw(n);
  const std::vector<std::function<void()>> variants = {
      [&] {
        two.kb.assignExternals(bench::flipChanges(two.world));
        sink = sink + two.kb.solve(1).models.at(0).symbols.size();
      },
      [&] {
        sink = sink +
               one.kb.assignAndSolve(bench::flipChanges(one.world), 1).models.at(0).symbols.size();
      },
      [&] { sink = sink + raw.cycle(); },
      [&] {
        sink = sink + oneBlocking.kb.assignAndSolve(bench::flipChanges(oneBlocking.world), 1)
                          .models.at(0)
                          .symbols.size();
      },
      [&] {
        sink = sink + oneShortSpin.kb.assignAndSolve(bench::flipChanges(oneShortSpin.world), 1)
                          .models.at(0)
                          .symbols.size();
      },
  };
  // Blocks of cycles of each variant in turn, so that load on the machine hits all alike; the
  // first cycle of each block warms the caches up for that variant and is not counted.
  constexpr std::size_t kBlock = 6;
  std::vector<std::vector<bench::Sample>> samples(variants.size());
  for (std::size_t done = 0; done < cycles; done += kBlock - 1) {
    for (std::size_t v = 0; v < variants.size(); ++v) {
      for (std::size_t c = 0; c < kBlock; ++c) {
        const auto sample = bench::timed(variants[v]);
        if (c > 0) {
          samples[v].push_back(sample);
        }
      }
    }
  }
  return {bench::medians(samples[0]), bench::medians(samples[1]), bench::medians(samples[2]),
          bench::medians(samples[3]), bench::medians(samples[4])};
}

double overhead(double ours, double raw) {
  return (ours / raw - 1) * 100;
}

}  // namespace

int main(int argc, char** argv) {
  bench::Table table("kb_wrapper");
  // 2 calls: assignExternals + solve; 1 call: assignAndSolve; 1, 50us: assignAndSolve with
  // handOffSpin 50 µs; 1, block: with handOffSpin 0 (every hand-off blocks instead of spinning
  // first). Overheads against raw.
  std::printf("%6s | %-56s | %-56s\n", "", "wall clock (median)", "process CPU (median)");
  std::printf("%6s | %8s %11s %11s %11s %11s | %8s %11s %11s %11s %11s\n", "N", "raw", "2 calls",
              "1 call", "1, 50us", "1, block", "raw", "2 calls", "1 call", "1, 50us", "1, block");
  for (int n : {100, 1000, 5000}) {
    const std::size_t cycles = n <= 1000 ? 300 : 60;
    const auto r = measure(n, cycles);
    const auto row = [](const Result& x, double bench::Medians::*field) {
      return std::array<double, 5>{x.raw.*field / 1e6, overhead(x.twoCalls.*field, x.raw.*field),
                                   overhead(x.oneCall.*field, x.raw.*field),
                                   overhead(x.oneCallShortSpin.*field, x.raw.*field),
                                   overhead(x.oneCallBlocking.*field, x.raw.*field)};
    };
    const auto w = row(r, &bench::Medians::wallNs);
    const auto c = row(r, &bench::Medians::cpuNs);
    std::printf(
        "%6d | %8.4f %+10.1f%% %+10.1f%% %+10.1f%% %+10.1f%% | %8.4f %+10.1f%% %+10.1f%% "
        "%+10.1f%% %+10.1f%%  (ms)\n",
        n, w[0], w[1], w[2], w[3], w[4], c[0], c[1], c[2], c[3], c[4]);
    const auto name = [n](const char* what) { return "cycle N=" + std::to_string(n) + " " + what; };
    const std::string peer = "raw clingo calls";
    table.add({name("assignExternals+solve, wall"), peer, r.twoCalls.wallNs, r.raw.wallNs});
    table.add({name("assignAndSolve, wall"), peer, r.oneCall.wallNs, r.raw.wallNs});
    table.add(
        {name("assignAndSolve spin 50us, wall"), peer, r.oneCallShortSpin.wallNs, r.raw.wallNs});
    table.add({name("assignAndSolve no spin, wall"), peer, r.oneCallBlocking.wallNs, r.raw.wallNs});
    table.add({name("assignExternals+solve, CPU"), peer, r.twoCalls.cpuNs, r.raw.cpuNs});
    table.add({name("assignAndSolve, CPU"), peer, r.oneCall.cpuNs, r.raw.cpuNs});
    table.add({name("assignAndSolve spin 50us, CPU"), peer, r.oneCallShortSpin.cpuNs, r.raw.cpuNs});
    table.add({name("assignAndSolve no spin, CPU"), peer, r.oneCallBlocking.cpuNs, r.raw.cpuNs});
  }
  table.report(bench::outputDir(argc, argv));
  return 0;
}
