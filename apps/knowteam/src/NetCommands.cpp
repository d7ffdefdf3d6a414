// knowteam net ...: watch the middleware's traffic (libs/net TrafficMonitor).
#include <fmt/format.h>

#include <chrono>
#include <iostream>

#include "Commands.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/core/SystemClock.hpp"
#include "knowteam/net/TeamKeyStore.hpp"
#include "knowteam/net/TrafficMonitor.hpp"

namespace knowteam::cli {

namespace {

struct MonitorOptions {
  std::vector<std::string> addresses;
  double interval = 1.0;
  std::size_t count = 0;
  std::string team;
  std::string keyDirectory;
};

void printSample(const net::TrafficSample& sample, double seconds) {
  std::cout << fmt::format("--- {:.1f} s\n", seconds);
  if (sample.traffic.empty()) {
    std::cout << "no traffic yet\n";
  } else {
    std::cout << fmt::format("{:<28} {:<26} {:>10} {:>10} {:>12}\n", "topic", "type", "messages",
                             "msg/s", "KiB/s");
    for (const auto& row : sample.traffic) {
      std::cout << fmt::format("{:<28} {:<26} {:>10} {:>10.1f} {:>12.1f}\n", row.topic, row.type,
                               row.messages, row.messagesPerSecond, row.bytesPerSecond / 1024);
    }
  }
  if (!sample.reported.empty()) {
    std::cout << fmt::format("{:<16} {:<20} {:<10} {:>10} {:>10} {:>12} {:>8} {:>8}\n", "agent",
                             "endpoint", "kind", "messages", "msg/s", "KiB/s", "dropped", "lost");
    for (const auto& r : sample.reported) {
      std::cout << fmt::format("{:<16} {:<20} {:<10} {:>10} {:>10.1f} {:>12.1f} {:>8} {:>8}\n",
                               r.agent, r.name, r.kind, r.messages, r.messagesPerSecond,
                               r.bytesPerSecond / 1024, r.dropped, r.lost);
    }
  }
  std::cout.flush();
}

void runMonitor(const MonitorOptions& options) {
  if (options.interval <= 0) {
    throw InputError("--interval must be more than 0 seconds");
  }
  net::SubscriberOptions subscriber;
  subscriber.name = "monitor";
  subscriber.logger = Logger("knowteam/net", std::make_shared<StreamSink>(), LogLevel::Warn);
  if (!options.team.empty()) {
    const net::TeamKeyStore store(options.keyDirectory.empty()
                                      ? net::TeamKeyStore::defaultDirectory()
                                      : std::filesystem::path(options.keyDirectory));
    subscriber.curveTeamKey = store.load(options.team).keys;
  }
  net::Context context;
  net::TrafficMonitor monitor(context, options.addresses, subscriber);
  SystemClock clock;
  const TimePoint start = clock.now();
  monitor.sample(start);
  const Duration interval = fromSeconds(options.interval);
  for (std::size_t printed = 0; options.count == 0 || printed < options.count; ++printed) {
    const TimePoint due = start + interval * static_cast<long>(printed + 1);
    for (TimePoint now = clock.now(); now < due; now = clock.now()) {
      monitor.poll(std::chrono::duration_cast<std::chrono::milliseconds>(due - now) +
                   std::chrono::milliseconds(1));
    }
    const TimePoint now = clock.now();
    printSample(monitor.sample(now), toSeconds(now - start));
  }
}

}  // namespace

void addNetCommands(CLI::App& app) {
  auto* net = app.add_subcommand("net", "The middleware: watch traffic and counters");
  net->require_subcommand(1);
  auto options = std::make_shared<MonitorOptions>();
  auto* monitor = net->add_subcommand(
      "monitor",
      "Listen on addresses and print message rates per topic and type, and the counters that "
      "agents' StatsReporters publish");
  monitor
      ->add_option("addresses", options->addresses,
                   "Publisher addresses to connect to (tcp://host:port, ipc://path, "
                   "epgm://ifaddr;group:port, norm://...)")
      ->required();
  monitor->add_option("-i,--interval", options->interval, "Seconds between two printouts")
      ->capture_default_str();
  monitor->add_option("-n,--count", options->count, "Printouts before exiting (0: until killed)")
      ->capture_default_str();
  monitor->add_option("--team", options->team, "Team key to decrypt CURVE traffic with");
  monitor->add_option("--key-dir", options->keyDirectory, "Key directory (see 'knowteam keys')");
  monitor->callback([options] { runMonitor(*options); });
}

}  // namespace knowteam::cli
