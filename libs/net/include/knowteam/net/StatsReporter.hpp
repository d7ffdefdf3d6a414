#pragma once

#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "knowteam/core/Clock.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"

namespace knowteam::net {

// Publishes the counters of an agent's publishers and subscribers as NetStats messages on topic
// "knowteam/stats", every `period` of `clock`, so `knowteam net monitor` can show them as rates.
// The watched Publishers and Subscribers must outlive the reporter.
class StatsReporter {
 public:
  static constexpr std::string_view kTopic = "knowteam/stats";

  StatsReporter(Publisher& out, std::string agent, Clock& clock);

  void watch(const Publisher& publisher);
  void watch(const Subscriber& subscriber);

  // Sends one report now.
  void report();
  // Sends a report every `period` until stop() or destruction.
  void start(Duration period);
  void stop() { timer_ = Timer(); }

 private:
  Publisher& out_;
  std::string agent_;
  Clock& clock_;
  std::mutex mutex_;
  std::vector<const Publisher*> publishers_;
  std::vector<const Subscriber*> subscribers_;
  Timer timer_;
};

}  // namespace knowteam::net
