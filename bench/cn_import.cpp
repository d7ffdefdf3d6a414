// Import rate of the ConceptNet store from a .csv.gz dump, against the floors in the same run:
// zlib decompression with line splitting, and the sqlite3 shell's .import of the same lines.
//   build/bin/bench/cn_import [OUTDIR] [EDGES]
// The dump is generated from real ConceptNet lines (the official test fixture, with dataset,
// license and sources; mixed languages), each start concept renamed so that every edge is new.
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

  // Ours: everything.
  const auto db = out / "cn_import.db";
  std::filesystem::remove(db);
  auto start = Clock::now();
  double cpu = cpuSeconds(RUSAGE_SELF);
  cs::ImportReport all;
  {
    cs::ConceptStore store(db);
    all = cs::importDump(store, gz);
  }
  const double ours = secondsSince(start);
  const double oursCpu = cpuSeconds(RUSAGE_SELF) - cpu;

  // Ours with the language filter most users want (--lang en).
  std::filesystem::remove(db);
  start = Clock::now();
  cpu = cpuSeconds(RUSAGE_SELF);
  cs::ImportReport en;
  {
    cs::ConceptStore store(db);
    cs::ImportOptions options;
    options.languages = {"en"};
    en = cs::importDump(store, gz, options);
  }
  const double oursEn = secondsSince(start);
  const double oursEnCpu = cpuSeconds(RUSAGE_SELF) - cpu;

  // Re-import into the full store: every edge is a duplicate.
  std::filesystem::remove(db);
  {
    cs::ConceptStore store(db);
    cs::importDump(store, gz);
  }
  start = Clock::now();
  cpu = cpuSeconds(RUSAGE_SELF);
  {
    cs::ConceptStore store(db);
    cs::importDump(store, gz);
  }
  const double again = secondsSince(start);
  const double againCpu = cpuSeconds(RUSAGE_SELF) - cpu;

  // Floor 1: decompress and split lines, nothing else.
  start = Clock::now();
  {
    gzFile in = gzopen(gz.c_str(), "rb");
    gzbuffer(in, 1 << 18);
    std::vector<char> buffer(1 << 20);
    std::size_t lines = 0;
    for (int n; (n = gzread(in, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0;) {
      for (int i = 0; i < n; ++i) {
        lines += buffer[static_cast<std::size_t>(i)] == '\n' ? 1 : 0;
      }
    }
    gzclose(in);
    if (lines != edges) {
      std::fprintf(stderr, "line count mismatch\n");
    }
  }
  const double floorGz = secondsSince(start);

  // Floor 2: the sqlite3 shell's .import of the plain lines into one table with a UNIQUE edge
  // URI (no JSON parsing, no concept table, no secondary indexes).
  const auto peerDb = out / "cn_import_peer.db";
  std::filesystem::remove(peerDb);
  const std::string command =
      "sqlite3 " + peerDb.string() +
      " 'CREATE TABLE edges(uri TEXT UNIQUE, rel, start, end, json);' '.mode tabs' '.import " +
      plain.string() + " edges' > /dev/null 2>&1";
  start = Clock::now();
  cpu = cpuSeconds(RUSAGE_CHILDREN);
  const int rc = std::system(command.c_str());
  const double sqliteShell = secondsSince(start);
  const double sqliteShellCpu = cpuSeconds(RUSAGE_CHILDREN) - cpu;
  if (rc != 0) {
    std::fprintf(stderr, "sqlite3 shell failed (is the sqlite3 package installed?)\n");
  }

  const double n = static_cast<double>(edges);
  std::string load;
  std::getline(std::ifstream("/proc/loadavg"), load);
  std::printf("\nload average (1, 5, 15 min): %s\n", load.c_str());
  std::printf("\n%-52s %9s %12s %9s %14s\n", "import", "seconds", "edges/s", "CPU s", "per CPU-s");
  auto row = [&](const char* name, double s, double count, double cpuS) {
    std::printf("%-52s %9.2f %12.0f %9.2f %14.0f\n", name, s, count / s, cpuS,
                cpuS > 0 ? count / cpuS : 0.0);
  };
  row("ours: .csv.gz, all languages", ours, static_cast<double>(all.added), oursCpu);
  row("ours: .csv.gz, --lang en (lines/s)", oursEn, n, oursEnCpu);
  row("ours: re-import, all duplicates (lines/s)", again, n, againCpu);
  row("floor: gzread + split lines", floorGz, n, 0);
  row("peer: sqlite3 shell .import (plain TSV)", sqliteShell, n, sqliteShellCpu);
  std::printf("full dump (34M lines) at our all-languages rate: %.0f s\n\n", 34.0e6 / (n / ours));

  bench::Table table("cn_import");
  table.add({"import .csv.gz all languages (per edge)", "sqlite3 shell .import (plain TSV)",
             ours / n * 1e9, sqliteShell / n * 1e9});
  table.add({"import .csv.gz --lang en (per line)", "gzread + split lines", oursEn / n * 1e9,
             floorGz / n * 1e9});
  table.add({"re-import, all duplicates (per line)", "sqlite3 shell .import (plain TSV)",
             again / n * 1e9, sqliteShell / n * 1e9});
  table.report(out);
  std::filesystem::remove(plain);
  std::filesystem::remove(peerDb);
  std::filesystem::remove(db);
  return all.added == edges ? 0 : 1;
}
