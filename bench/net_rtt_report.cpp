#include "net_rtt_report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "BenchTable.hpp"

namespace knowteam::bench::rtt {
namespace {

namespace fs = std::filesystem;

std::string svgPlot(const std::vector<Case>& cases) {
  const double w = 900, h = 560, left = 80, right = 220, top = 30, bottom = 60;
  double maxY = 1, minY = 1e9;
  double maxX = 1;
  for (const auto& c : cases) {
    for (const auto& r : c.rows) {
      if (r.received == 0)
        continue;
      maxY = std::max(maxY, r.median);
      minY = std::min(minY, r.median);
      maxX = std::max(maxX, static_cast<double>(r.ints * 4));
    }
  }
  minY = std::pow(10, std::floor(std::log10(std::max(minY, 1.0))));
  maxY = std::pow(10, std::ceil(std::log10(maxY)));
  const double minX = 4;
  auto x = [&](double v) {
    return left + (std::log10(v) - std::log10(minX)) / (std::log10(maxX) - std::log10(minX)) *
                      (w - left - right);
  };
  auto y = [&](double v) {
    return h - bottom -
           (std::log10(v) - std::log10(minY)) / (std::log10(maxY) - std::log10(minY)) *
               (h - top - bottom);
  };
  const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                           "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
       "fill='white'/>\n";
  s << "<text x='" << left
    << "' y='18' font-size='14'>bench/net_rtt: median round-trip time "
       "(log-log)</text>\n";
  for (double v = minY; v <= maxY * 1.001; v *= 10) {
    s << "<line x1='" << left << "' x2='" << w - right << "' y1='" << y(v) << "' y2='" << y(v)
      << "' stroke='#ddd'/><text x='" << left - 6 << "' y='" << y(v) + 4 << "' text-anchor='end'>"
      << v << " µs</text>\n";
  }
  for (double v = minX; v <= maxX * 1.001; v *= 16) {
    const double px = x(v);
    std::string label = v >= 1048576 ? std::to_string(static_cast<long>(v / 1048576)) + " MiB"
                        : v >= 1024  ? std::to_string(static_cast<long>(v / 1024)) + " KiB"
                                     : std::to_string(static_cast<long>(v)) + " B";
    s << "<line x1='" << px << "' x2='" << px << "' y1='" << top << "' y2='" << h - bottom
      << "' stroke='#eee'/><text x='" << px << "' y='" << h - bottom + 16
      << "' text-anchor='middle'>" << label << "</text>\n";
  }
  s << "<text x='" << (left + w - right) / 2 << "' y='" << h - 20
    << "' text-anchor='middle'>payload (bytes of int32)</text>\n";
  int i = 0;
  for (const auto& c : cases) {
    if (c.rows.empty())
      continue;
    const char* colour = colours[i % 10];
    s << "<polyline fill='none' stroke='" << colour << "' stroke-width='2' points='";
    for (const auto& r : c.rows) {
      if (r.received > 0)
        s << x(static_cast<double>(r.ints * 4)) << "," << y(r.median) << " ";
    }
    s << "'/>\n<text x='" << w - right + 10 << "' y='" << top + 16 * i + 10 << "' fill='" << colour
      << "'>" << c.name << "</text>\n";
    ++i;
  }
  s << "</svg>\n";
  return s.str();
}

const Row* rowAt(const Case& c, std::size_t ints) {
  for (const auto& r : c.rows) {
    if (r.ints == ints && r.received > 0)
      return &r;
  }
  return nullptr;
}

}  // namespace

// Adds the RESULT lines of one round to the rows of a case.
void merge(const std::string& out, std::vector<Row>& rows) {
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    Row r;
    if (!(words >> tag >> r.ints >> r.sent >> r.received) || tag != "RESULT")
      continue;
    auto it =
        std::find_if(rows.begin(), rows.end(), [&](const Row& x) { return x.ints == r.ints; });
    if (it == rows.end()) {
      rows.push_back(Row{r.ints, 0, 0, {}});
      it = rows.end() - 1;
    }
    it->sent += r.sent;
    it->received += r.received;
    double rtt = 0;
    while (words >> rtt)
      it->rtts.push_back(rtt);
  }
}

void report(const std::vector<Case>& cases, const fs::path& outDir) {
  // Table: median µs and loss per case and size.
  std::printf("\nnet_rtt: median round-trip time in µs (loss %% in brackets when not 0)\n");
  std::printf("%10s", "payload B");
  for (const auto& c : cases) {
    if (!c.rows.empty())
      std::printf(" %15s", c.name.c_str());
  }
  std::printf("\n");
  std::size_t maxInts = 0;
  for (const auto& c : cases) {
    for (const auto& r : c.rows)
      maxInts = std::max(maxInts, r.ints);
  }
  for (std::size_t ints = 1; ints <= maxInts; ints *= 2) {
    std::printf("%10zu", ints * 4);
    for (const auto& c : cases) {
      if (c.rows.empty())
        continue;
      const Row* r = nullptr;
      for (const auto& row : c.rows) {
        if (row.ints == ints)
          r = &row;
      }
      if (r == nullptr || r->received == 0) {
        std::printf(" %15s", "-");
      } else if (r->lossPct() > 0) {
        char cell[64];
        std::snprintf(cell, sizeof cell, "%.1f [%.1f%%]", r->median, r->lossPct());
        std::printf(" %15s", cell);
      } else {
        std::printf(" %15.1f", r->median);
      }
    }
    std::printf("\n");
  }

  // Ratios and goals, all from this run.
  std::map<std::string, const Case*> byName;
  for (const auto& c : cases)
    byName[c.name] = &c;
  nlohmann::json json = {{"benchmark", "net_rtt"},
                         {"cases", nlohmann::json::array()},
                         {"ratios", nlohmann::json::array()},
                         {"goals", nlohmann::json::array()}};
  struct Ratio {
    std::string ours, peer;
  };
  const std::vector<Ratio> ratios = {
      {"knowteam-tcp", "ros-tcp"},     {"knowteam-tcp", "zmq-tcp"},
      {"knowteam-ipc", "zmq-ipc"},     {"knowteam-epgm", "zmq-epgm"},
      {"knowteam-tcp", "fastdds-udp"}, {"knowteam-ipc", "fastdds-shm"},
      {"knowteam-tcp", "tcp-socket"},  {"zmq-tcp", "tcp-socket"},
      {"knowteam-ipc", "pipe"},        {"zmq-ipc", "pipe"}};
  const auto width = [](const Ratio& r) {
    return static_cast<int>(r.ours.size() + r.peer.size() + 1);
  };
  std::printf("\nratios of median RTTs (ours / peer), per payload size in bytes\n%10s",
              "payload B");
  for (const auto& r : ratios)
    std::printf(" %*s", width(r), (r.ours + "/" + r.peer).c_str());
  std::printf("\n");
  double worstRos = 0, worstZmq = 0, worstSmall = 0;
  bool tcpLoss = false;
  for (std::size_t ints = 1; ints <= maxInts; ints *= 2) {
    std::printf("%10zu", ints * 4);
    for (const auto& r : ratios) {
      const Case* a = byName[r.ours];
      const Case* b = byName[r.peer];
      const Row* ra = a ? rowAt(*a, ints) : nullptr;
      const Row* rb = b ? rowAt(*b, ints) : nullptr;
      if (ra && rb) {
        const double q = ra->median / rb->median;
        std::printf(" %*.2f", width(r), q);
        json["ratios"].push_back(
            {{"ours", r.ours}, {"peer", r.peer}, {"ints", ints}, {"ratio", q}});
        if (r.peer == "ros-tcp")
          worstRos = std::max(worstRos, q);
        if (r.peer.rfind("zmq-", 0) == 0 && r.ours != "knowteam-epgm")
          worstZmq = std::max(worstZmq, q);
      } else {
        std::printf(" %*s", width(r), "-");
      }
    }
    std::printf("\n");
    for (const char* name : {"knowteam-ipc", "knowteam-tcp"}) {
      const Case* c = byName[name];
      if (const Row* r = c ? rowAt(*c, ints) : nullptr; r && ints * 4 <= 1024) {
        worstSmall = std::max(worstSmall, r->median);
      }
    }
  }
  if (const Case* c = byName["knowteam-tcp"]) {
    for (const auto& r : c->rows)
      tcpLoss = tcpLoss || r.received < r.sent;
  }
  auto goal = [&](const std::string& what, bool met, double value) {
    printGoal(what, met, value);
    json["goals"].push_back({{"goal", what}, {"met", met}, {"value", value}});
  };
  std::printf("\n");
  goal("median RTT <= 60 us for payloads <= 1 KiB over ipc and tcp (us)", worstSmall <= 60,
       worstSmall);
  goal("knowteam-tcp <= 0.5 x ros-tcp at every size (worst ratio)", worstRos > 0 && worstRos <= 0.5,
       worstRos);
  goal("no loss over tcp at any size (lost messages)", !tcpLoss, tcpLoss ? 1 : 0);
  goal("knowteam <= 1.2 x raw zmq over ipc and tcp (worst ratio)", worstZmq > 0 && worstZmq <= 1.2,
       worstZmq);

  fs::create_directories(outDir);
  std::ofstream csv(outDir / "net_rtt.csv");
  csv << "case,payload_ints,payload_bytes,sent,received,loss_pct,median_us,mean_us,p90_us,p99_us\n";
  for (const auto& c : cases) {
    if (!c.skipped.empty())
      std::printf("skipped %s: %s\n", c.name.c_str(), c.skipped.c_str());
    nlohmann::json jc = {
        {"name", c.name}, {"skipped", c.skipped}, {"rows", nlohmann::json::array()}};
    for (const auto& r : c.rows) {
      csv << c.name << "," << r.ints << "," << r.ints * 4 << "," << r.sent << "," << r.received
          << "," << r.lossPct() << "," << r.median << "," << r.mean << "," << r.p90 << "," << r.p99
          << "\n";
      jc["rows"].push_back({{"ints", r.ints},
                            {"sent", r.sent},
                            {"received", r.received},
                            {"median_us", r.median},
                            {"mean_us", r.mean},
                            {"p90_us", r.p90},
                            {"p99_us", r.p99}});
    }
    json["cases"].push_back(jc);
  }
  std::ofstream(outDir / "net_rtt.json") << json.dump(2) << "\n";
  std::ofstream(outDir / "net_rtt.svg") << svgPlot(cases);
  std::printf("results written to %s/net_rtt.{csv,json,svg}\n", outDir.c_str());
}

}  // namespace knowteam::bench::rtt
