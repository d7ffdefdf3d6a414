#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "knowteam/core/Time.hpp"
#include "knowteam/net/SchemaNames.hpp"
#include "knowteam/net/Subscriber.hpp"

namespace knowteam::net {

// One line of what the monitor saw on the wire since the previous sample.
struct TrafficRate {
  std::string topic;
  std::string type;
  std::uint64_t messages = 0;  // since the monitor started
  std::uint64_t bytes = 0;
  double messagesPerSecond = 0;
  double bytesPerSecond = 0;
};

// One publisher or subscriber as its agent's StatsReporter described it.
struct ReportedRate {
  std::string agent;
  std::string name;
  std::string kind;            // "publisher" or "subscriber"
  std::uint64_t messages = 0;  // sent or received so far
  std::uint64_t dropped = 0;
  std::uint64_t lost = 0;
  double messagesPerSecond = 0;  // between the last two reports
  double bytesPerSecond = 0;
};

struct TrafficSample {
  std::vector<TrafficRate> traffic;    // sorted by topic, then type
  std::vector<ReportedRate> reported;  // sorted by agent, then name
};

// Listens to every topic on some addresses and counts what passes, per topic and message type,
// and collects the NetStats reports of agents' StatsReporters. `knowteam net monitor` prints it.
// Driven from its owner's loop: poll(), then sample() now and then.
class TrafficMonitor {
 public:
  TrafficMonitor(Context& context, const std::vector<std::string>& addresses,
                 SubscriberOptions options = {},
                 SchemaNames names = SchemaNames::withKnownSchemas());

  std::size_t poll(std::chrono::milliseconds timeout) { return subscriber_.poll(timeout); }
  // Rates over the time since the previous sample (`now` from the caller's clock).
  TrafficSample sample(TimePoint now);
  SubscriberCounters counters() const { return subscriber_.counters(); }

 private:
  struct Tally {
    std::uint64_t messages = 0;
    std::uint64_t bytes = 0;
    std::uint64_t messagesAtSample = 0;
    std::uint64_t bytesAtSample = 0;
  };
  struct Report {
    std::string kind;
    std::uint64_t messages = 0, bytes = 0, dropped = 0, lost = 0;
    std::int64_t timeNs = 0;
    bool reported = false;
    double messagesPerSecond = 0, bytesPerSecond = 0;
  };

  Subscriber subscriber_;
  SchemaNames names_;
  std::map<std::pair<std::string, std::uint64_t>, Tally> tallies_;
  std::map<std::pair<std::string, std::string>, Report> reports_;
  TimePoint lastSample_{};
  bool sampled_ = false;
};

}  // namespace knowteam::net
