#include "knowteam/net/StatsReporter.hpp"

#include "knowteam/net/schemas/NetStats.capnp.h"

namespace knowteam::net {

namespace {

void fillAddresses(schema::EndpointStats::Builder out, const std::vector<std::string>& addresses) {
  auto list = out.initAddresses(static_cast<unsigned>(addresses.size()));
  for (unsigned i = 0; i < addresses.size(); ++i) {
    list.set(i, addresses[i]);
  }
}

}  // namespace

StatsReporter::StatsReporter(Publisher& out, std::string agent, Clock& clock)
    : out_(out), agent_(std::move(agent)), clock_(clock) {}

void StatsReporter::watch(const Publisher& publisher) {
  std::lock_guard lock(mutex_);
  publishers_.push_back(&publisher);
}

void StatsReporter::watch(const Subscriber& subscriber) {
  std::lock_guard lock(mutex_);
  subscribers_.push_back(&subscriber);
}

void StatsReporter::report() {
  capnp::MallocMessageBuilder message;
  auto stats = message.initRoot<schema::NetStats>();
  stats.setAgent(agent_);
  stats.setTimeNs(clock_.now().time_since_epoch().count());
  {
    std::lock_guard lock(mutex_);
    auto endpoints =
        stats.initEndpoints(static_cast<unsigned>(publishers_.size() + subscribers_.size()));
    unsigned i = 0;
    for (const Publisher* p : publishers_) {
      auto e = endpoints[i++];
      const auto c = p->counters();
      e.setName(p->name());
      e.setKind(schema::EndpointStats::Kind::PUBLISHER);
      fillAddresses(e, p->addresses());
      e.setSent(c.sent);
      e.setDropped(c.dropped);
      e.setBytes(c.bytes);
    }
    for (const Subscriber* s : subscribers_) {
      auto e = endpoints[i++];
      const auto c = s->counters();
      e.setName(s->name());
      e.setKind(schema::EndpointStats::Kind::SUBSCRIBER);
      fillAddresses(e, s->addresses());
      e.setReceived(c.received);
      e.setDropped(c.dropped);
      e.setBytes(c.bytes);
      e.setLost(c.lost);
    }
  }
  out_.publish<schema::NetStats>(kTopic, message);
}

void StatsReporter::start(Duration period) {
  timer_ = clock_.startPeriodic(period, [this] { report(); });
}

}  // namespace knowteam::net
