// Benchmark 4 of issue 3: 100,000 extension-query register/unregister cycles, time per cycle
// and resident memory, with compaction (the default policy: after 256 removed queries, or once
// their atoms outnumber the live ones) and without. Each variant runs in its own child process
// so that one's memory does not count for the other. Without
// compaction every cycle gets slower (clingo keeps every released section and each step costs in
// proportion to all of them), so that variant runs fewer cycles (default 2,000).
//   build/bin/bench/kb_extension [OUTDIR] [CYCLES] [CYCLES_WITHOUT_COMPACTION]
// Goal: with compaction, memory after the run at most twice what it was after 1,000 cycles.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sys/wait.h>
#include <tuple>
#include <unistd.h>

#include "BenchTable.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

using namespace knowteam;

namespace {

struct Run {
  double nsPerCycle = 0;
  double nsPerCycleLastTenth = 0;  // the last 10 % of the cycles
  double rssAfter1000 = 0;         // MiB
  double rssAfterRun = 0;          // MiB
  std::uint64_t compactions = 0;
};

double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0;
  long resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / 1048576.0;
}

Run run(std::size_t cycles, std::size_t threshold) {
  kb::KnowledgeBaseOptions options;
  options.compactionThreshold = threshold;
  kb::KnowledgeBase kb(options);
  kb.add("base", {}, "task(1..20). robot(r1;r2;r3). type(T, search) :- task(T), T \\ 2 = 0.");
  kb.ground("base");
  const auto templates = kb::FilterQuery::parse("filteredTask(wildcard)");
  Run out;
  const auto start = std::chrono::steady_clock::now();
  auto lastTenth = start;
  for (std::size_t i = 0; i < cycles; ++i) {
    if (i == cycles - cycles / 10) {
      lastTenth = std::chrono::steady_clock::now();
    }
    const auto id = kb.extend("filteredTask(X) :- task(X), type(X, search).", templates);
    kb.unregister(id);
    if (i + 1 == 1000) {
      out.rssAfter1000 = residentMiB();
    }
  }
  const auto end = std::chrono::steady_clock::now();
  out.nsPerCycle =
      std::chrono::duration<double, std::nano>(end - start).count() / static_cast<double>(cycles);
  out.nsPerCycleLastTenth = std::chrono::duration<double, std::nano>(end - lastTenth).count() /
                            static_cast<double>(cycles / 10);
  out.rssAfterRun = residentMiB();
  out.compactions = kb.statistics().compactions;
  return out;
}

// Runs one variant in a child process and reads its figures back through a pipe.
Run inChild(std::size_t cycles, std::size_t threshold) {
  int fds[2];
  if (::pipe(fds) != 0) {
    std::perror("pipe");
    return {};
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    const Run r = run(cycles, threshold);
    const auto written = ::write(fds[1], &r, sizeof r);
    ::_exit(written == static_cast<ssize_t>(sizeof r) ? 0 : 1);
  }
  ::close(fds[1]);
  Run r;
  const auto got = ::read(fds[0], &r, sizeof r);
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (got != static_cast<ssize_t>(sizeof r) || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "benchmark child failed\n");
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t cycles = argc > 2 ? std::stoul(argv[2]) : 100000;
  const std::size_t cyclesWithout = argc > 3 ? std::stoul(argv[3]) : 2000;
  const Run with = inChild(cycles, kb::KnowledgeBaseOptions{}.compactionThreshold);
  const Run without = inChild(cyclesWithout, 0);
  std::printf("%-20s %8s %10s %14s %14s %14s %12s\n", "variant", "cycles", "us/cycle",
              "us/cycle last", "RSS@1000 MiB", "RSS@end MiB", "compactions");
  for (const auto& [name, n, r] : {std::tuple{"with compaction", cycles, with},
                                   {"without compaction", cyclesWithout, without}}) {
    std::printf("%-20s %8zu %10.1f %14.1f %14.1f %14.1f %12llu\n", name, n, r.nsPerCycle / 1000,
                r.nsPerCycleLastTenth / 1000, r.rssAfter1000, r.rssAfterRun,
                static_cast<unsigned long long>(r.compactions));
  }
  std::printf("with compaction: memory after the run / after 1000 cycles = %.2f (goal <= 2)\n",
              with.rssAfterRun / with.rssAfter1000);
  bench::Table table("kb_extension");
  table.add({"extend+unregister, with compaction", "same without compaction", with.nsPerCycle,
             without.nsPerCycle});
  table.add({"  the same, last 10 % of the cycles", "same without compaction",
             with.nsPerCycleLastTenth, without.nsPerCycleLastTenth});
  table.report(bench::outputDir(argc, argv));
  const auto file = bench::outputDir(argc, argv) / "kb_extension_memory.json";
  nlohmann::json memory = {
      {"cycles", cycles},
      {"cycles_without_compaction", cyclesWithout},
      {"with_compaction",
       {{"rss_after_1000_mib", with.rssAfter1000},
        {"rss_after_run_mib", with.rssAfterRun},
        {"compactions", with.compactions}}},
      {"without_compaction",
       {{"rss_after_1000_mib", without.rssAfter1000}, {"rss_after_run_mib", without.rssAfterRun}}}};
  std::ofstream(file) << memory.dump(2) << "\n";
  std::printf("memory figures written to %s\n", file.c_str());
  return 0;
}
