#include "knowteam/net/TrafficMonitor.hpp"

#include "knowteam/net/StatsReporter.hpp"
#include "knowteam/net/schemas/NetStats.capnp.h"

namespace knowteam::net {

TrafficMonitor::TrafficMonitor(Context& context, const std::vector<std::string>& addresses,
                               SubscriberOptions options, SchemaNames names)
    : subscriber_(context, std::move(options)), names_(std::move(names)) {
  subscriber_.onOtherTypes([this](const MessageInfo& info, capnp::MessageReader&) {
    auto& tally = tallies_[{std::string(info.topic), info.schemaId}];
    ++tally.messages;
    tally.bytes += info.bytes;
  });
  subscriber_.on<schema::NetStats>([this](const MessageInfo& info, schema::NetStats::Reader stats) {
    auto& tally = tallies_[{std::string(info.topic), info.schemaId}];
    ++tally.messages;
    tally.bytes += info.bytes;
    for (auto e : stats.getEndpoints()) {
      auto& report = reports_[{stats.getAgent().cStr(), e.getName().cStr()}];
      const bool publisher = e.getKind() == schema::EndpointStats::Kind::PUBLISHER;
      const std::uint64_t messages = publisher ? e.getSent() : e.getReceived();
      const double seconds = static_cast<double>(stats.getTimeNs() - report.timeNs) * 1e-9;
      if (report.reported && seconds > 0) {
        report.messagesPerSecond = static_cast<double>(messages - report.messages) / seconds;
        report.bytesPerSecond = static_cast<double>(e.getBytes() - report.bytes) / seconds;
      }
      report.kind = publisher ? "publisher" : "subscriber";
      report.messages = messages;
      report.bytes = e.getBytes();
      report.dropped = e.getDropped();
      report.lost = e.getLost();
      report.timeNs = stats.getTimeNs();
      report.reported = true;
    }
  });
  for (const auto& address : addresses) {
    subscriber_.connect(address);
  }
  subscriber_.subscribeAll();
}

TrafficSample TrafficMonitor::sample(TimePoint now) {
  const double seconds = sampled_ ? toSeconds(now - lastSample_) : 0.0;
  TrafficSample out;
  for (auto& [key, tally] : tallies_) {
    TrafficRate rate{key.first, names_.nameOf(key.second), tally.messages, tally.bytes};
    if (seconds > 0) {
      rate.messagesPerSecond =
          static_cast<double>(tally.messages - tally.messagesAtSample) / seconds;
      rate.bytesPerSecond = static_cast<double>(tally.bytes - tally.bytesAtSample) / seconds;
    }
    tally.messagesAtSample = tally.messages;
    tally.bytesAtSample = tally.bytes;
    out.traffic.push_back(std::move(rate));
  }
  for (const auto& [key, report] : reports_) {
    out.reported.push_back(ReportedRate{key.first, key.second, report.kind, report.messages,
                                        report.dropped, report.lost, report.messagesPerSecond,
                                        report.bytesPerSecond});
  }
  lastSample_ = now;
  sampled_ = true;
  return out;
}

}  // namespace knowteam::net
