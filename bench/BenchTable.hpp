#pragma once

// A small harness for KnowTeam's benchmark programs: each case runs a body many times, the median
// of several repetitions is reported in ns per operation, next to a peer measured in the same run
// as a ratio. Results are printed as a table and written as JSON under build/bench/.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace knowteam::bench {

struct Case {
  std::string name;
  std::string peer;  // empty: no peer
  double nsPerOp = 0;
  double peerNsPerOp = 0;
};

// Median ns per operation of `body`, which performs `ops` operations per call.
inline double measure(const std::function<void()>& body, std::size_t ops, int repetitions = 7) {
  std::vector<double> samples;
  body();  // warm-up
  for (int r = 0; r < repetitions; ++r) {
    const auto start = std::chrono::steady_clock::now();
    body();
    const auto end = std::chrono::steady_clock::now();
    samples.push_back(std::chrono::duration<double, std::nano>(end - start).count() /
                      static_cast<double>(ops));
  }
  std::sort(samples.begin(), samples.end());
  return samples[samples.size() / 2];
}

// One goal line under a benchmark's table: what the issue asks (with the unit of `value`), met
// or not in this run, and the measured value.
inline void printGoal(const std::string& what, bool met, double value) {
  std::printf("goal %-66s %s (%.2f)\n", what.c_str(), met ? "met" : "NOT MET", value);
}

class Table {
 public:
  explicit Table(std::string benchmark) : benchmark_(std::move(benchmark)) {}

  void add(Case c) { cases_.push_back(std::move(c)); }

  // A goal of the issue the benchmark checks, printed under the table and written to the JSON:
  // what it asks (with the unit of `value`), whether this run met it, and the measured value.
  void goal(std::string what, bool met, double value) {
    goals_.push_back({std::move(what), met, value});
  }

  // Prints the table and writes build/bench/<benchmark>.json (directory from argv or default).
  void report(const std::filesystem::path& outDir) const {
    std::printf("%-44s %14s %-28s %14s %8s\n", "case", "ns/op", "peer", "peer ns/op", "ratio");
    nlohmann::json out = {{"benchmark", benchmark_}, {"cases", nlohmann::json::array()}};
    for (const auto& c : cases_) {
      const double ratio = c.peer.empty() ? 0.0 : c.nsPerOp / c.peerNsPerOp;
      if (c.peer.empty()) {
        std::printf("%-44s %14.1f %-28s %14s %8s\n", c.name.c_str(), c.nsPerOp, "-", "-", "-");
      } else {
        std::printf("%-44s %14.1f %-28s %14.1f %8.2f\n", c.name.c_str(), c.nsPerOp, c.peer.c_str(),
                    c.peerNsPerOp, ratio);
      }
      out["cases"].push_back({{"name", c.name},
                              {"ns_per_op", c.nsPerOp},
                              {"peer", c.peer},
                              {"peer_ns_per_op", c.peerNsPerOp},
                              {"ratio", ratio}});
    }
    out["goals"] = nlohmann::json::array();
    for (const auto& g : goals_) {
      printGoal(g.what, g.met, g.value);
      out["goals"].push_back({{"goal", g.what}, {"met", g.met}, {"value", g.value}});
    }
    std::filesystem::create_directories(outDir);
    const auto file = outDir / (benchmark_ + ".json");
    std::ofstream(file) << out.dump(2) << "\n";
    std::printf("results written to %s\n", file.c_str());
  }

 private:
  struct Goal {
    std::string what;
    bool met = false;
    double value = 0;
  };

  std::string benchmark_;
  std::vector<Case> cases_;
  std::vector<Goal> goals_;
};

// Output directory: first argument, else build/bench relative to the working directory. A first
// argument that starts with '-' is an option, not a folder: --help / -h print where the usage is
// written and exit 0, anything else is an error (exit 2), so no folder named like an option is
// made.
inline std::filesystem::path outputDir(int argc, char** argv) {
  if (argc > 1 && argv[1][0] == '-') {
    const std::string option = argv[1];
    const std::string name = std::filesystem::path(argv[0]).filename().string();
    const bool help = option == "--help" || option == "-h";
    std::fprintf(help ? stdout : stderr,
                 "%s%s: usage: %s [OUTDIR] [ARGS]: the results go to OUTDIR (default "
                 "build/bench); ARGS are written at the top of bench/%s.cpp and in "
                 "docs/BENCHMARKS.md\n",
                 help ? "" : ("unknown option " + option + "; ").c_str(), name.c_str(),
                 name.c_str(), name.c_str());
    std::exit(help ? 0 : 2);
  }
  return argc > 1 ? std::filesystem::path(argv[1]) : std::filesystem::path("build/bench");
}

}  // namespace knowteam::bench
