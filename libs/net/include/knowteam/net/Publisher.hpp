#pragma once

#include <capnp/generated-header-support.h>
#include <capnp/message.h>
#include <zmq.hpp>

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "knowteam/net/Context.hpp"
#include "knowteam/net/Counters.hpp"
#include "knowteam/net/CurveKeyPair.hpp"

namespace knowteam::net {

namespace detail {
class FramePool;
}

struct PublisherOptions {
  std::string name = "publisher";
  int sendQueueLimit = 1000;                // messages per subscriber before ZeroMQ drops (SNDHWM)
  std::size_t maxMessageBytes = 64u << 20;  // larger messages are refused with InputError
  int lingerMs = 100;                       // how long closing waits for queued messages
  int multicastRateKbps = 1000000;          // epgm/pgm/norm send rate (ZeroMQ's default: 100)
  // A message moved into publish() that is at least this large travels as one frame per
  // segment, straight from the builder's memory (no copy); smaller ones are copied into one
  // frame (ZeroMQ copies frames below 8 KiB into its send batch anyway; docs/BENCHMARKS.md).
  std::size_t zeroCopyMinBytes = 8 * 1024;
  std::optional<CurveKeyPair> curveTeamKey;  // encrypt; let in only holders of this team key
};

// Sends Cap'n Proto messages, each with its own topic, to every address it is bound or
// connected to. No broker: subscribers connect to it, or it connects to them, or both join a
// multicast group. Thread-safe: several threads may publish on one Publisher.
class Publisher {
 public:
  explicit Publisher(Context& context, PublisherOptions options = {});
  ~Publisher();
  Publisher(const Publisher&) = delete;
  Publisher& operator=(const Publisher&) = delete;

  // Returns the endpoint ZeroMQ bound (tcp://127.0.0.1:* gives the real port).
  std::string bind(std::string_view address);
  void connect(std::string_view address);

  // Sends `message`, whose root is a T. Throws InputError for a bad topic or an oversized
  // message; the message is then not sent (and counted as dropped).
  template <typename T>
  void publish(std::string_view topic, capnp::MessageBuilder& message) {
    publishAs(topic, capnp::typeId<T>(), message);
  }
  void publishAs(std::string_view topic, std::uint64_t schemaId, capnp::MessageBuilder& message);

  // The same for a message given away: large messages (PublisherOptions::zeroCopyMinBytes) are
  // sent without copying, ZeroMQ's frames referencing the builder's segments, and the builder is
  // destroyed when ZeroMQ is done with them, perhaps later on ZeroMQ's I/O thread (so its
  // destructor must not need this thread). The fastest way to send large messages.
  template <typename T>
  void publish(std::string_view topic, std::unique_ptr<capnp::MessageBuilder> message) {
    publishAs(topic, capnp::typeId<T>(), std::move(message));
  }
  void publishAs(std::string_view topic, std::uint64_t schemaId,
                 std::unique_ptr<capnp::MessageBuilder> message);

  PublisherCounters counters() const;
  const std::string& name() const { return options_.name; }
  std::vector<std::string> addresses() const;
  std::uint64_t senderId() const { return senderId_; }

 private:
  PublisherOptions options_;
  mutable std::mutex mutex_;  // a ZeroMQ socket is not thread-safe
  zmq::socket_t socket_;
  std::vector<std::string> addresses_;
  std::uint64_t senderId_;
  std::uint64_t sequence_ = 0;
  void refuseIfOversized(std::string_view topic, std::size_t size);

  PublisherCounters counters_;
  std::unique_ptr<detail::FramePool> frames_;
};

}  // namespace knowteam::net
