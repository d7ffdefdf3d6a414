#pragma once

#include <capnp/generated-header-support.h>
#include <capnp/message.h>
#include <zmq.hpp>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <future>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <unordered_map>
#include <vector>

#include "knowteam/core/Logger.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/net/Counters.hpp"
#include "knowteam/net/CurveKeyPair.hpp"
#include "knowteam/net/Decoder.hpp"

namespace knowteam::net {

struct SubscriberOptions {
  std::string name = "subscriber";
  int receiveQueueLimit = 1000;              // messages ZeroMQ queues before dropping (RCVHWM)
  std::size_t maxMessageBytes = 64u << 20;   // larger messages are dropped as oversized
  int multicastRateKbps = 1000000;           // epgm/pgm/norm rate (ZeroMQ's default: 100)
  std::optional<CurveKeyPair> curveTeamKey;  // needed to receive from a CURVE publisher
  Logger logger;                             // drops are logged here, once per kind
};

// What a handler learns about a message besides its content. Views: valid during the call.
struct MessageInfo {
  std::string_view topic;
  std::uint64_t schemaId = 0;
  std::uint64_t senderId = 0;
  std::uint64_t sequence = 0;
  std::size_t bytes = 0;  // of all its frames
  bool zeroCopy = false;  // no word of it was copied
  std::size_t frames =
      1;  // 1, or a header frame and one per segment (docs/formats/net-envelope.md)
};

// Receives Cap'n Proto messages from every address it is connected or bound to, keeps those
// whose topic it subscribed to, and hands each to the handler registered for its type.
// Handlers run either on the Subscriber's own receive thread (start()) or inside poll(), called
// from the owner's loop. Without a receive thread the Subscriber belongs to one thread at a time.
class Subscriber {
 public:
  using RawHandler = std::function<void(const MessageInfo&, capnp::MessageReader&)>;

  explicit Subscriber(Context& context, SubscriberOptions options = {});
  ~Subscriber();
  Subscriber(const Subscriber&) = delete;
  Subscriber& operator=(const Subscriber&) = delete;

  // These may be called while the receive thread runs; they are carried out on it.
  std::string bind(std::string_view address);
  void connect(std::string_view address);
  // Exactly this topic ("robot" does not match "robot2").
  void subscribe(std::string_view topic);
  void unsubscribe(std::string_view topic);
  void subscribeAll();

  // Registers the handler for messages whose root is a T; replaces an earlier one.
  // `handler(const MessageInfo&, typename T::Reader)`. Only before start().
  template <typename T, typename Handler>
  void on(Handler handler) {
    onSchema(capnp::typeId<T>(),
             [h = std::move(handler)](const MessageInfo& info, capnp::MessageReader& reader) {
               h(info, reader.getRoot<T>());
             });
  }
  void onSchema(std::uint64_t schemaId, RawHandler handler);
  // Receives messages of every type that has no handler (instead of dropping them).
  void onOtherTypes(RawHandler handler);

  void start();
  void stop();
  bool running() const { return thread_.joinable(); }

  // Waits up to `timeout` for messages, then handles those that arrived, at most maxMessages.
  // Returns how many frames it took from the socket. Throws StateError while start()ed.
  std::size_t poll(std::chrono::milliseconds timeout, std::size_t maxMessages = 1000);

  SubscriberCounters counters() const;
  const std::string& name() const { return options_.name; }
  std::vector<std::string> addresses() const;

 private:
  void onSocket(std::function<void()> command);
  void requireStopped(const char* what) const;
  void receiveLoop();
  std::size_t drain(std::size_t maxMessages);
  bool receive(std::vector<zmq::message_t>& frames, std::size_t& count, bool& tooMany);
  void handle(std::span<const zmq::message_t> frames);
  void drop(DropReason reason, const std::string& detail);
  void trackSequence(std::uint64_t senderId, std::uint64_t sequence);

  SubscriberOptions options_;
  Context& context_;
  zmq::socket_t socket_;
  Decoder decoder_;
  DecodedMessage decoded_;
  std::vector<std::span<const std::byte>> frameViews_;
  std::unordered_map<std::uint64_t, RawHandler> handlers_;
  RawHandler otherTypes_;
  std::unordered_map<std::uint64_t, std::uint64_t> lastSequence_;

  mutable std::mutex mutex_;  // commands_, addresses_, wakeSender_
  std::vector<std::packaged_task<void()>> commands_;
  std::vector<std::string> addresses_;
  std::optional<zmq::socket_t> wakeSender_;    // used under mutex_
  std::optional<zmq::socket_t> wakeReceiver_;  // used by the receive thread only
  std::atomic<bool> stopRequested_{false};
  std::thread thread_;

  struct AtomicCounters {
    std::atomic<std::uint64_t> received{0}, dropped{0}, bytes{0}, lost{0}, zeroCopy{0}, copied{0},
        copiedBytes{0};
    std::array<std::atomic<std::uint64_t>, kDropReasonCount> droppedBy{};
    std::array<std::atomic<bool>, kDropReasonCount> logged{};
  } counters_;
};

}  // namespace knowteam::net
