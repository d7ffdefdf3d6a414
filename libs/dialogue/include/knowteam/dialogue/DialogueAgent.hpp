#pragma once

#include <atomic>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <stop_token>
#include <string>
#include <vector>

#include "knowteam/core/Clock.hpp"
#include "knowteam/core/Logger.hpp"
#include "knowteam/dialogue/AdmissionControl.hpp"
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
  // Replay protection and per-peer rate limits for every request this agent answers (the act
  // log, the freshness window, the rate), and the freshness window for the replies it receives.
  AdmissionOptions admission;
  // Stamps the acts this agent sends and measures the age of those it receives (tests set it).
  WallClock wallClock = wallClockNs;
};

// One participant in dialogues over the middleware: a robot with a knowledge base (give it a
// DialogueManager) or a human at `knowteam teach` (no manager: it only asks and listens).
// It publishes sealed speech acts on the topic "act/<receiver id>" and subscribes to its own,
// opens every act it receives, drops those from unknown keys or with a forged sender, and those
// sealed outside the freshness window, hands replies to the dialogue they answer and requests to
// the manager (or the console handler), whose reply it records in its act log and then sends
// back. A request seen before gets that reply again and is not handed on twice, also after a
// restart; a peer over its rate is refused (AdmissionControl).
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
  // Returns as soon as the reply arrives; waits on the clock, so a SimulatedClock's time passes
  // only when it is advanced. The receiver answers a resent act once and repeats its first reply.
  SpeechAct requestReliably(AgentId to, Performative performative, Content content,
                            Duration timeout, Duration resend);
  // A request from this agent to `to`, with a fresh id and the time now, not sent yet: keep it
  // to send it again later with resendReliably(), e.g. after this process or the receiver
  // restarted (InputError if performative and content do not fit).
  SpeechAct makeRequest(AgentId to, Performative performative, Content content);
  // requestReliably() for an act made before (by makeRequest, or by an earlier incarnation of
  // this agent: same id, same time): sends it now and every `resend` until its reply arrives,
  // or throws DialogueTimeout after `timeout`. The receiver answers every copy with its first
  // reply, so a client that lost the reply (or its receiver's restart lost the link) asks again
  // with the same act and learns what became of it. InputError for an act that is no request
  // of this agent (another sender, or one that answers an act); StateError while a dialogue for
  // the act is open already.
  SpeechAct resendReliably(const SpeechAct& act, Duration timeout, Duration resend);
  // Sends without waiting for a reply.
  void send(const SpeechAct& act);

  // Knowledge-based cooperation: asks every teammate the same filter query, waits for their
  // answers (until the timeout), and merges the literals they hold in every model into `beliefs`
  // with who said it and when. Returns how many teammates answered.
  std::size_t askTeam(const std::string& templates, BeliefStore& beliefs,
                      std::optional<Duration> timeout = {});

  const Identity& identity() const { return self_; }
  std::uint64_t dropped() const { return dropped_.load(); }
  // Acts sealed outside the freshness window; requests answered again from the act log; and
  // requests refused for their sender's rate.
  std::uint64_t staleDropped() const { return admission_.staleDropped(); }
  std::uint64_t duplicatesAnswered() const { return admission_.duplicatesAnswered(); }
  std::uint64_t rateLimited() const { return admission_.rateLimited(); }

 private:
  void receive(const net::MessageInfo& info, schema::SealedAct::Reader sealed);
  void receiveReply(const SpeechAct& reply, const Peer& from);
  void answer(const SpeechAct& request, const Peer& from, bool consoleRequest);
  SpeechAct replyOf(const SpeechAct& request, const Peer& from, bool consoleRequest);
  void publishSealed(const SpeechAct& act, AgentId receiver, const std::string& publicKey);
  SpeechAct replyTo(const SpeechAct& request, Content content);
  std::uint64_t nextId();
  std::int64_t wallNow() const;
  // resendReliably() sleeps on the clock with this token; receive() stops it with the reply.
  std::stop_token awaitReply(std::uint64_t requestId);
  void wakeWaiter(std::uint64_t requestId);
  void forgetWaiter(std::uint64_t requestId);

  Identity self_;
  Directory peers_;
  Clock& clock_;
  DialogueManager* manager_;
  ConsoleHandler console_;
  DialogueAgentOptions options_;
  Logger log_;
  OpenDialogues open_;
  AdmissionControl admission_;
  std::mutex waitersMutex_;
  std::map<std::uint64_t, std::stop_source> waiters_;  // by request id
  net::Publisher publisher_;
  net::Subscriber subscriber_;
  std::mutex idMutex_;
  std::mt19937_64 ids_;
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace knowteam::dialogue
