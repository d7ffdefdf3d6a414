#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/dialogue/Identity.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/net/CurveKeyPair.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"

namespace knowteam::servicerobots::agent {

struct DialogueLinkOptions {
  std::string inbox = "tcp://127.0.0.1:*";   // where others talk to this robot (bound)
  std::string outbox = "tcp://127.0.0.1:*";  // where others hear this robot (bound)
  std::vector<std::string> peerInboxes;      // teammates' inboxes to talk to
  std::vector<std::string> peerOutboxes;     // teammates' outboxes to hear
  std::optional<net::CurveKeyPair> teamKey;  // encrypt the transport too
};

// A live robot's speech acts over the middleware, on the wire of libs/dialogue's DialogueAgent
// (sealed SpeechActs on "act/<receiver id>"; `knowteam teach` talks to it like to `knowteam
// agent`), but polled on the robot's own thread: every act that arrives, request or reply, goes
// to the robot (RobotAgent::receive), which routes Commands, taught Informs and Queries on its
// knowledge base to its DialogueManager and handles teammates' sightings itself. Acts from
// unknown keys or with a forged sender are dropped unread.
class DialogueLink {
 public:
  using Handler = std::function<void(const dialogue::SpeechAct& act, const dialogue::Peer& from)>;

  DialogueLink(net::Context& context, dialogue::Identity self, dialogue::Directory peers,
               DialogueLinkOptions options = {});

  const std::string& inboxEndpoint() const { return inbox_; }
  const std::string& outboxEndpoint() const { return outbox_; }
  const dialogue::Identity& identity() const { return self_; }
  const dialogue::Directory& peers() const { return peers_; }

  // Seals the act for each receiver and publishes it. InputError for an unknown receiver.
  void send(const dialogue::SpeechAct& act);
  // Opens what arrived within `timeout` and hands each act to `handle`; returns how many.
  std::size_t poll(std::chrono::milliseconds timeout, const Handler& handle);
  std::uint64_t dropped() const { return dropped_; }

 private:
  dialogue::Identity self_;
  dialogue::Directory peers_;
  net::Publisher publisher_;
  net::Subscriber subscriber_;
  std::string inbox_, outbox_;
  std::vector<std::pair<dialogue::SpeechAct, const dialogue::Peer*>> arrived_;
  std::uint64_t dropped_ = 0;
};

}  // namespace knowteam::servicerobots::agent
