#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/core/Logger.hpp"
#include "knowteam/engine/team/TeamChannel.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/net/CurveKeyPair.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"

namespace knowteam::net {

struct NetworkTeamChannelOptions {
  std::string name = "team";
  std::vector<std::string> bind;    // where this agent's publisher listens (tcp://, ipc://)
  std::vector<std::string> peers;   // teammates' publishers to subscribe to
  std::vector<std::string> groups;  // multicast groups (epgm://, norm://): send and receive
  std::optional<CurveKeyPair> curveTeamKey;
  // Topics of the agents' own messages (publishTopic) this channel receives.
  std::vector<std::string> topics;
  Logger logger;
};

// The engine's TeamChannel over the middleware: each engine message is a Cap'n Proto message on
// its own topic (team/plantree, team/sync, ...), published to every bound, peer-facing or
// multicast address and received on a receive thread, which hands it to the engine (the engine
// queues it for its next iteration). No broker. Messages that fail to encode are counted and
// logged, never thrown at the engine.
class NetworkTeamChannel final : public engine::TeamChannel {
 public:
  NetworkTeamChannel(Context& context, NetworkTeamChannelOptions options);
  ~NetworkTeamChannel() override;
  NetworkTeamChannel(const NetworkTeamChannel&) = delete;
  NetworkTeamChannel& operator=(const NetworkTeamChannel&) = delete;

  void send(const engine::TeamMessage& message) override;
  void setReceiver(Receiver receiver) override;

  // The addresses the publisher bound (tcp://127.0.0.1:* resolved to its port).
  const std::vector<std::string>& bound() const { return bound_; }
  // Later teammates: subscribe to one more publisher.
  void addPeer(const std::string& address);
  // The team's own messages beside the engine's: JSON text on a topic (docs/formats/
  // net-envelope.md, "Topic messages"), received by the teammates whose options name the topic.
  using TopicReceiver =
      std::function<void(const std::string& topic, AgentId sender, const std::string& payload)>;
  void publishTopic(const std::string& topic, AgentId sender, const std::string& payload);
  void setTopicReceiver(TopicReceiver receiver);
  PublisherCounters sent() const { return publisher_.counters(); }
  SubscriberCounters received() const { return subscriber_.counters(); }

 private:
  void deliver(const MessageInfo& info, capnp::MessageReader& reader);
  void deliverTopic(const MessageInfo& info, capnp::MessageReader& reader);

  NetworkTeamChannelOptions options_;
  Publisher publisher_;
  Subscriber subscriber_;
  std::vector<std::string> bound_;
  std::mutex receiverMutex_;
  Receiver receiver_;
  TopicReceiver topicReceiver_;
};

}  // namespace knowteam::net
