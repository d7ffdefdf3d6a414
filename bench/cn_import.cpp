// Import rate of the ConceptNet store from a .csv.gz dump, against the floors in the same run:
// zlib decompression with line splitting, and the sqlite3 shell's .import of the same lines.
//   build/bin/bench/cn_import [OUTDIR] [EDGES]
// The dump is generated from real ConceptNet lines (the official test fixture, with dataset,
// license and sources; mixed languages), each start concept renamed so that every edge is new.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <vector>
#include <zlib.h>

#include "BenchTable.hpp"
#include "knowteam/commonsense/ConceptStore.hpp"
#include "knowteam/commonsense/DumpImporter.hpp"

using namespace knowteam;
namespace cs = knowteam::commonsense;
using Clock = std::chrono::steady_clock;

namespace {

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU seconds of this process (all its threads) or of its finished children.
double cpuSeconds(int who) {
  rusage u{};
  getrusage(who, &u);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec / 1e6; };
  return s(u.ru_utime) + s(u.ru_stime);
}

std::vector<std::vector<std::string>> templates() {
  std::ifstream in(std::string(KNOWTEAM_SHARED_DIR) + "/conceptnet/format-sample-assertions.csv");
  std::vector<std::vector<std::string>> out;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string part; std::getline(s, part, '\t');) {
      f.push_back(part);
    }
    if (f.size() == 5 && f[1] != "/r/ExternalURL") {
      out.push_back(f);
    }
  }
  return out;
}

// Writes `edges` dump lines to file.csv.gz and file.csv; returns the number of English-English.
std::size_t writeDump(const std::filesystem::path& gzPath, const std::filesystem::path& plain,
                      std::size_t edges) {
  const auto t = templates();
  gzFile gz = gzopen(gzPath.c_str(), "wb6");
  std::ofstream csv(plain);
  std::size_t english = 0;
  std::string line;
  for (std::size_t i = 0; i < edges; ++i) {
    const auto& f = t[i % t.size()];
    // Four edges share a start concept, as the real dump has about four edges per concept.
    const std::string start = f[2] + "_" + std::to_string(i / 4);
    line = "/a/[" + f[1] + "/," + start + "/," + f[3] + "/]\t" + f[1] + "\t" + start + "\t" + f[3] +
           "\t" + f[4] + "\n";
    gzwrite(gz, line.data(), static_cast<unsigned>(line.size()));
    csv << line;
    english += (start.rfind("/c/en/", 0) == 0 && f[3].rfind("/c/en/", 0) == 0) ? 1 : 0;
  }
  gzclose(gz);
  return english;
}

}  // namespace

int main(int argc, char** argv) {
  const auto out = bench::outputDir(argc, argv);
  const std::size_t edges = argc > 2 ? std::stoul(argv[2]) : 500000;
  std::filesystem::create_directories(out);
  const auto gz = out / "cn_import_dump.csv.gz";
  const auto plain = out / "cn_import_dump.csv";
  if (argc > 3 && std::string(argv[3]) == "--import-only") {
    // For profiling (perf record): one all-languages import of a dump written before.
    const auto db = out / "cn_import.db";
    std::filesystem::remove(db);
    cs::ConceptStore store(db);
    const auto start = Clock::now();
    const auto report = cs::importDump(store, gz);
    std::printf("%llu edges in %.2f s\n", static_cast<unsigned long long>(report.added),
                secondsSince(start));
    return 0;
  }
  const auto english = writeDump(gz, plain, edges);
  std::printf("dump: %zu edges (%zu English-English), %.1f MiB gzip\n", edges, english,
              static_cast<double>(std::filesystem::file_size(gz)) / (1 << 20));

  const double n = static_cast<double>(edges);
  const auto db = out / "cn_import.db";
  const auto peerDb = out / "cn_import_peer.db";
  struct Timing {
    double seconds = 0, cpu = 0;
  };
  enum Case { kAll, kEnglish, kAgain, kFloor, kShell, kCases };
  std::vector<Timing> runs[kCases];
  std::vector<std::string> loads;
  std::uint64_t added = 0;
  constexpr int kRounds = 3;
  for (int round = 0; round < kRounds; ++round) {
    // Ours with the language filter most users want (--lang en).
    std::filesystem::remove(db);
    auto start = Clock::now();
    double cpu = cpuSeconds(RUSAGE_SELF);
    {
      cs::ConceptStore store(db);
      cs::ImportOptions options;
      options.languages = {"en"};
      cs::importDump(store, gz, options);
    }
    runs[kEnglish].push_back({secondsSince(start), cpuSeconds(RUSAGE_SELF) - cpu});

    // Ours: everything, into an empty store.
    std::filesystem::remove(db);
    start = Clock::now();
    cpu = cpuSeconds(RUSAGE_SELF);
    {
      cs::ConceptStore store(db);
      added = cs::importDump(store, gz).added;
    }
    runs[kAll].push_back({secondsSince(start), cpuSeconds(RUSAGE_SELF) - cpu});

    // Re-import into that store: every edge is a duplicate.
    start = Clock::now();
    cpu = cpuSeconds(RUSAGE_SELF);
    {
      cs::ConceptStore store(db);
      cs::importDump(store, gz);
    }
    runs[kAgain].push_back({secondsSince(start), cpuSeconds(RUSAGE_SELF) - cpu});

    // Floor: decompress and split lines, nothing else.
    start = Clock::now();
    cpu = cpuSeconds(RUSAGE_SELF);
    {
      gzFile in = gzopen(gz.c_str(), "rb");
      gzbuffer(in, 1 << 18);
      std::vector<char> buffer(1 << 20);
      std::size_t lines = 0;
      for (int k; (k = gzread(in, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0;) {
        for (int i = 0; i < k; ++i) {
          lines += buffer[static_cast<std::size_t>(i)] == '\n' ? 1 : 0;
        }
      }
      gzclose(in);
      if (lines != edges) {
        std::fprintf(stderr, "line count mismatch\n");
      }
    }
    runs[kFloor].push_back({secondsSince(start), cpuSeconds(RUSAGE_SELF) - cpu});

    // Peer: the sqlite3 shell's .import of the plain lines into one table with a UNIQUE edge
    // URI (no JSON parsing, no concept table, no secondary indexes), default settings.
    std::filesystem::remove(peerDb);
    const std::string command =
        "sqlite3 " + peerDb.string() +
        " 'CREATE TABLE edges(uri TEXT UNIQUE, rel, start, end, json);' '.mode tabs' '.import " +
        plain.string() + " edges' > /dev/null 2>&1";
    start = Clock::now();
    cpu = cpuSeconds(RUSAGE_CHILDREN);
    const int rc = std::system(command.c_str());
    runs[kShell].push_back({secondsSince(start), cpuSeconds(RUSAGE_CHILDREN) - cpu});
    if (rc != 0) {
      std::fprintf(stderr, "sqlite3 shell failed (is the sqlite3 package installed?)\n");
    }
    std::string load;
    std::getline(std::ifstream("/proc/loadavg"), load);
    loads.push_back(load);
  }

  auto sorted = [&](Case c, double Timing::*f) {
    std::vector<double> v;
    for (const auto& t : runs[c]) {
      v.push_back(t.*f);
    }
    std::sort(v.begin(), v.end());
    return v;
  };
  auto best = [&](Case c, double Timing::*f) { return sorted(c, f).front(); };
  auto median = [&](Case c, double Timing::*f) { return sorted(c, f)[kRounds / 2]; };
  std::printf("\n");
  for (int round = 0; round < kRounds; ++round) {
    std::printf("load average after round %d (1, 5, 15 min): %s\n", round + 1,
                loads[static_cast<std::size_t>(round)].c_str());
  }
  std::printf("\n%-44s %17s %21s %15s %19s\n", "import, 3 rounds", "s best / median",
              "per s best / median", "CPU s best/med", "per CPU-s best");
  const char* names[kCases] = {"ours: .csv.gz, all languages (edges)",
                               "ours: .csv.gz, --lang en (lines)",
                               "ours: re-import, all duplicates (lines)",
                               "floor: gzread + split lines", "peer: sqlite3 shell .import (TSV)"};
  for (int c = 0; c < kCases; ++c) {
    const auto k = static_cast<Case>(c);
    const double count = k == kAll ? static_cast<double>(added) : n;
    std::printf("%-44s %8.2f / %6.2f %10.0f / %8.0f %6.2f / %6.2f %19.0f\n", names[c],
                best(k, &Timing::seconds), median(k, &Timing::seconds),
                count / best(k, &Timing::seconds), count / median(k, &Timing::seconds),
                best(k, &Timing::cpu), median(k, &Timing::cpu),
                best(k, &Timing::cpu) > 0 ? count / best(k, &Timing::cpu) : 0.0);
  }
  std::printf("full dump (34M lines) at our median all-languages rate: %.0f s, best %.0f s\n\n",
              34.0e6 / (n / median(kAll, &Timing::seconds)),
              34.0e6 / (n / best(kAll, &Timing::seconds)));

  bench::Table table("cn_import");
  auto ns = [&](Case c) { return median(c, &Timing::seconds) / n * 1e9; };
  table.add({"import .csv.gz all languages (median, per edge)", "sqlite3 shell .import (TSV)",
             ns(kAll), ns(kShell)});
  table.add({"import all languages, CPU (median, per edge)", "sqlite3 shell .import CPU",
             median(kAll, &Timing::cpu) / n * 1e9, median(kShell, &Timing::cpu) / n * 1e9});
  table.add({"import .csv.gz --lang en (median, per line)", "gzread + split lines", ns(kEnglish),
             ns(kFloor)});
  table.add({"re-import, all duplicates (median, per line)", "sqlite3 shell .import (TSV)",
             ns(kAgain), ns(kShell)});
  const double rate = static_cast<double>(added) / median(kAll, &Timing::seconds);
  table.goal("import >= 200,000 edges/s from .csv.gz (median of the rounds, edges/s)",
             rate >= 200000, rate);
  const double fullDump = 34.0e6 / (n / median(kAll, &Timing::seconds));
  table.goal("the full dump in under 3 minutes at that rate (s)", fullDump < 180, fullDump);
  table.report(out);
  std::filesystem::remove(plain);
  std::filesystem::remove(peerDb);
  std::filesystem::remove(db);
  return added == edges ? 0 : 1;
}
