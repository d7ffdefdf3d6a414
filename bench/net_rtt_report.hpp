#pragma once

// Results of bench/net_rtt: rows per case and payload size, and the report (table, ratios, goals,
// CSV, JSON, SVG plot).
#include <algorithm>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

namespace knowteam::bench::rtt {

struct Row {
  std::size_t ints = 0;
  int sent = 0;
  int received = 0;
  std::vector<double> rtts;
  double median = 0, mean = 0, p90 = 0, p99 = 0;
  double lossPct() const { return sent == 0 ? 0 : 100.0 * (sent - received) / sent; }
  void summarise() {
    std::sort(rtts.begin(), rtts.end());
    auto at = [&](double q) {
      return rtts.empty()
                 ? 0.0
                 : rtts[std::min(rtts.size() - 1,
                                 static_cast<std::size_t>(q * static_cast<double>(rtts.size())))];
    };
    median = at(0.5);
    p90 = at(0.9);
    p99 = at(0.99);
    mean = rtts.empty()
               ? 0.0
               : std::accumulate(rtts.begin(), rtts.end(), 0.0) / static_cast<double>(rtts.size());
  }
};

struct Case {
  std::string name;     // knowteam-tcp
  std::string program;  // path
  std::string impl;     // knowteam, zmq, or empty for peers that take only the transport
  std::string transport;
  std::string skipped;  // why it did not run
  std::vector<Row> rows;
};

// Adds the RESULT lines that one round of a case printed to its rows.
void merge(const std::string& out, std::vector<Row>& rows);

// Prints the table of medians, the ratios and the goals; writes net_rtt.{csv,json,svg} in outDir.
void report(const std::vector<Case>& cases, const std::filesystem::path& outDir);

}  // namespace knowteam::bench::rtt
