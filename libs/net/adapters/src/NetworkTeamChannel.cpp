#include "knowteam/net/NetworkTeamChannel.hpp"

#include "knowteam/core/Error.hpp"
#include "knowteam/net/EngineMessageCodec.hpp"
#include "knowteam/net/schemas/TopicMessage.capnp.h"

namespace knowteam::net {

namespace {

constexpr std::string_view kTopicPrefix = "topic/";

PublisherOptions publisherOptions(const NetworkTeamChannelOptions& o) {
  PublisherOptions p;
  p.name = o.name;
  p.curveTeamKey = o.curveTeamKey;
  return p;
}

SubscriberOptions subscriberOptions(const NetworkTeamChannelOptions& o) {
  SubscriberOptions s;
  s.name = o.name;
  s.curveTeamKey = o.curveTeamKey;
  s.logger = o.logger;
  return s;
}

}  // namespace

NetworkTeamChannel::NetworkTeamChannel(Context& context, NetworkTeamChannelOptions options)
    : options_(std::move(options)),
      publisher_(context, publisherOptions(options_)),
      subscriber_(context, subscriberOptions(options_)) {
  for (const auto& a : options_.bind) {
    bound_.push_back(publisher_.bind(a));
  }
  for (const auto& g : options_.groups) {
    publisher_.connect(g);
    subscriber_.connect(g);
  }
  for (const auto& p : options_.peers) {
    subscriber_.connect(p);
  }
  for (const auto topic : engineTopics()) {
    subscriber_.subscribe(topic);
  }
  for (const auto id : engineSchemaIds()) {
    subscriber_.onSchema(id, [this](const MessageInfo& info, capnp::MessageReader& reader) {
      deliver(info, reader);
    });
  }
  for (const auto& topic : options_.topics) {
    subscriber_.subscribe(std::string(kTopicPrefix) + topic);
  }
  subscriber_.onSchema(capnp::typeId<schema::TopicMessage>(),
                       [this](const MessageInfo& info, capnp::MessageReader& reader) {
                         deliverTopic(info, reader);
                       });
  subscriber_.start();
}

NetworkTeamChannel::~NetworkTeamChannel() {
  subscriber_.stop();
}

void NetworkTeamChannel::addPeer(const std::string& address) {
  subscriber_.connect(address);
}

void NetworkTeamChannel::send(const engine::TeamMessage& message) {
  capnp::MallocMessageBuilder builder;
  const auto schemaId = encode(message, builder);
  try {
    publisher_.publishAs(topicOf(message), schemaId, builder);
  } catch (const Error& e) {
    options_.logger.warn("team message {} not sent: {}", engine::typeName(message), e.what());
  }
}

void NetworkTeamChannel::setReceiver(Receiver receiver) {
  std::lock_guard lock(receiverMutex_);
  receiver_ = std::move(receiver);
}

void NetworkTeamChannel::publishTopic(const std::string& topic, AgentId sender,
                                      const std::string& payload) {
  capnp::MallocMessageBuilder builder;
  auto message = builder.initRoot<schema::TopicMessage>();
  message.setSender(sender.value());
  message.setPayload(payload);
  publisher_.publish<schema::TopicMessage>(std::string(kTopicPrefix) + topic, builder);
}

void NetworkTeamChannel::setTopicReceiver(TopicReceiver receiver) {
  std::lock_guard lock(receiverMutex_);
  topicReceiver_ = std::move(receiver);
}

void NetworkTeamChannel::deliverTopic(const MessageInfo& info, capnp::MessageReader& reader) {
  std::string topic, payload;
  AgentId sender;
  try {
    const auto message = reader.getRoot<schema::TopicMessage>();
    topic = std::string(info.topic).substr(kTopicPrefix.size());
    sender = AgentId(message.getSender());
    payload = message.getPayload().cStr();
  } catch (const kj::Exception& e) {
    options_.logger.warn("dropping a malformed topic message on {}: {}", info.topic,
                         e.getDescription().cStr());
    return;
  }
  std::lock_guard lock(receiverMutex_);
  if (topicReceiver_) {
    topicReceiver_(topic, sender, payload);
  }
}

void NetworkTeamChannel::deliver(const MessageInfo& info, capnp::MessageReader& reader) {
  std::optional<engine::TeamMessage> message;
  try {
    message = decode(info.schemaId, reader);
  } catch (const kj::Exception& e) {
    options_.logger.warn("dropping a malformed team message on {}: {}", info.topic,
                         e.getDescription().cStr());
    return;
  }
  if (!message) {
    return;
  }
  std::lock_guard lock(receiverMutex_);
  if (receiver_) {
    receiver_(*message);
  }
}

}  // namespace knowteam::net
