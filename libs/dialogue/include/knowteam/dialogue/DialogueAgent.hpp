#pragma once

#include <atomic>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "knowteam/core/Clock.hpp"
#include "knowteam/core/Logger.hpp"
#include "knowteam/dialogue/BeliefStore.hpp"
#include "knowteam/dialogue/DialogueManager.hpp"
#include "knowteam/dialogue/Identity.hpp"
#include "knowteam/dialogue/OpenDialogues.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"
#include "knowteam/dialogue/schemas/SpeechAct.capnp.h"
#include "knowteam/net/Context.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"

namespace knowteam::dialogue {

struct DialogueAgentOptions {
  std::optional<net::CurveKeyPair> teamKey;  // encrypt the transport too (libs/net CURVE)
  Duration defaultTimeout = std::chrono::seconds(5);
};

// One participant in dialogues over the middleware: a robot with a knowledge base (give it a
// DialogueManager) or a human at `knowteam teach` (no manager: it only asks and listens).
// It publishes sealed speech acts on the topic "act/<receiver id>" and subscribes to its own,
// opens every act it receives, drops those from unknown keys or with a forged sender, hands
// replies to the dialogue they answer and requests to the manager, whose reply it sends back.
class DialogueAgent {
 public:
  DialogueAgent(net::Context& context, Identity self, Directory peers, Clock& clock,
                DialogueManager* manager = nullptr, DialogueAgentOptions options = {},
                Logger log = {});
  ~DialogueAgent();
  DialogueAgent(const DialogueAgent&) = delete;
  DialogueAgent& operator=(const DialogueAgent&) = delete;

  // Two ways to meet, mixable: peers that all bind and connect to each other (a team), or an
  // agent that binds both sockets and clients that connect to them (`knowteam teach`).
  // Where others connect to hear this agent (its publisher); returns the bound endpoint.
  std::string bind(const std::string& address);
  // Listen to a peer's bound publisher.
  void connect(const std::string& address);
  // Where others connect to talk to this agent (its subscriber); returns the bound endpoint.
  std::string bindInbox(const std::string& address);
  // Talk to a peer's bound inbox.
  void connectToInbox(const std::string& address);
  void start();
  void stop();

  // The knowledge-base console: ConsoleRequests from known peers go to `handler` (which decides
  // who may use it, and answers a resent request as it did the first time), not to the manager.
  // Without a handler they are refused. A console request sealed by an unknown key is refused
  // with that reason too (sealed for that key), so a console learns why it gets nowhere; every
  // other act from an unknown key is still dropped unread. Call before start().
  using ConsoleHandler = std::function<ConsoleReply(const SpeechAct& request, const Peer& from)>;
  void serveConsole(ConsoleHandler handler);

  // Opens a dialogue with `to`; the future holds its reply or throws DialogueTimeout.
  std::future<SpeechAct> request(AgentId to, Performative performative, Content content,
                                 std::optional<Duration> timeout = {});
  // Like request(), but sends the act again every `resend` until the reply arrives, for links
  // that may still be coming up (PUB/SUB drops what it sends before a subscription arrives).
  // The receiver answers a resent act once and repeats its first reply.
  SpeechAct requestReliably(AgentId to, Performative performative, Content content,
                            Duration timeout, Duration resend);
  // Sends without waiting for a reply.
  void send(const SpeechAct& act);

  // Knowledge-based cooperation: asks every teammate the same filter query, waits for their
  // answers (until the timeout), and merges the literals they hold in every model into `beliefs`
  // with who said it and when. Returns how many teammates answered.
  std::size_t askTeam(const std::string& templates, BeliefStore& beliefs,
                      std::optional<Duration> timeout = {});

  const Identity& identity() const { return self_; }
  std::uint64_t dropped() const { return dropped_.load(); }

 private:
  void receive(const net::MessageInfo& info, schema::SealedAct::Reader sealed);
  void publishSealed(const SpeechAct& act, AgentId receiver, const std::string& publicKey);
  SpeechAct consoleReply(const SpeechAct& request, ConsoleReply reply);
  std::uint64_t nextId();
  SpeechAct makeAct(AgentId to, Performative performative, Content content);

  Identity self_;
  Directory peers_;
  Clock& clock_;
  DialogueManager* manager_;
  ConsoleHandler console_;
  DialogueAgentOptions options_;
  Logger log_;
  OpenDialogues open_;
  net::Publisher publisher_;
  net::Subscriber subscriber_;
  std::mutex idMutex_;
  std::mt19937_64 ids_;
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace knowteam::dialogue
