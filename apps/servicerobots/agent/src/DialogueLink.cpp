#include "knowteam/servicerobots/agent/DialogueLink.hpp"

#include <capnp/message.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/dialogue/Sealer.hpp"
#include "knowteam/dialogue/schemas/SpeechAct.capnp.h"

namespace knowteam::servicerobots::agent {

namespace {

std::string topicOf(AgentId id) {
  return "act/" + id.toString();  // as DialogueAgent
}

net::PublisherOptions publisherOptions(const dialogue::Identity& self,
                                       const DialogueLinkOptions& o) {
  net::PublisherOptions p;
  p.name = self.name + "/dialogue";
  p.curveTeamKey = o.teamKey;
  return p;
}

net::SubscriberOptions subscriberOptions(const dialogue::Identity& self,
                                         const DialogueLinkOptions& o) {
  net::SubscriberOptions s;
  s.name = self.name + "/dialogue";
  s.curveTeamKey = o.teamKey;
  return s;
}

}  // namespace

DialogueLink::DialogueLink(net::Context& context, dialogue::Identity self,
                           dialogue::Directory peers, DialogueLinkOptions options)
    : self_(std::move(self)),
      peers_(std::move(peers)),
      publisher_(context, publisherOptions(self_, options)),
      subscriber_(context, subscriberOptions(self_, options)) {
  inbox_ = subscriber_.bind(options.inbox);
  outbox_ = publisher_.bind(options.outbox);
  for (const auto& a : options.peerInboxes)
    publisher_.connect(a);
  for (const auto& a : options.peerOutboxes)
    subscriber_.connect(a);
  subscriber_.subscribe(topicOf(self_.id));
  subscriber_.on<dialogue::schema::SealedAct>(
      [this](const net::MessageInfo&, dialogue::schema::SealedAct::Reader sealed) {
        dialogue::Opened opened;
        try {
          opened = dialogue::open(sealed, self_);
        } catch (const Error&) {
          ++dropped_;
          return;
        }
        const dialogue::Peer* from = peers_.findByKey(opened.senderKey);
        if (!from || opened.act.sender != from->id) {
          ++dropped_;
          return;
        }
        arrived_.emplace_back(std::move(opened.act), from);
      });
}

void DialogueLink::send(const dialogue::SpeechAct& act) {
  for (const AgentId receiver : act.receivers) {
    const dialogue::Peer* peer = peers_.find(receiver);
    if (!peer)
      throw InputError("no peer with id " + receiver.toString() + " is known",
                       Location::ofElement(self_.name));
    capnp::MallocMessageBuilder message;
    dialogue::seal(act, self_, peer->publicKey, message);
    publisher_.publish<dialogue::schema::SealedAct>(topicOf(receiver), message);
  }
}

std::size_t DialogueLink::poll(std::chrono::milliseconds timeout, const Handler& handle) {
  subscriber_.poll(timeout);
  std::vector<std::pair<dialogue::SpeechAct, const dialogue::Peer*>> acts;
  acts.swap(arrived_);
  for (const auto& [act, from] : acts)
    handle(act, *from);
  return acts.size();
}

}  // namespace knowteam::servicerobots::agent
