#include "knowteam/dialogue/DialogueAgent.hpp"

#include <capnp/message.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/dialogue/Sealer.hpp"

namespace knowteam::dialogue {

namespace {

std::string topicOf(AgentId id) {
  return "act/" + id.toString();
}

net::PublisherOptions publisherOptions(const Identity& self, const DialogueAgentOptions& o) {
  net::PublisherOptions p;
  p.name = self.name + "/dialogue";
  p.curveTeamKey = o.teamKey;
  return p;
}

net::SubscriberOptions subscriberOptions(const Identity& self, const DialogueAgentOptions& o,
                                         const Logger& log) {
  net::SubscriberOptions s;
  s.name = self.name + "/dialogue";
  s.curveTeamKey = o.teamKey;
  s.logger = log;
  return s;
}

}  // namespace

DialogueAgent::DialogueAgent(net::Context& context, Identity self, Directory peers, Clock& clock,
                             DialogueManager* manager, DialogueAgentOptions options, Logger log)
    : self_(std::move(self)),
      peers_(std::move(peers)),
      clock_(clock),
      manager_(manager),
      options_(std::move(options)),
      log_(std::move(log)),
      open_(clock),
      admission_(clock, options_.wallClock, options_.admission, log_),
      publisher_(context, publisherOptions(self_, options_)),
      subscriber_(context, subscriberOptions(self_, options_, log_)),
      ids_(std::random_device{}()) {
  subscriber_.subscribe(topicOf(self_.id));
  subscriber_.on<schema::SealedAct>(
      [this](const net::MessageInfo& info, schema::SealedAct::Reader sealed) {
        receive(info, sealed);
      });
}

DialogueAgent::~DialogueAgent() {
  stop();
}

std::string DialogueAgent::bind(const std::string& address) {
  return publisher_.bind(address);
}

void DialogueAgent::connect(const std::string& address) {
  subscriber_.connect(address);
}

std::string DialogueAgent::bindInbox(const std::string& address) {
  return subscriber_.bind(address);
}

void DialogueAgent::connectToInbox(const std::string& address) {
  publisher_.connect(address);
}

void DialogueAgent::start() {
  if (!subscriber_.running()) {
    subscriber_.start();
  }
}

void DialogueAgent::stop() {
  if (subscriber_.running()) {
    subscriber_.stop();
  }
}

std::uint64_t DialogueAgent::nextId() {
  std::lock_guard lock(idMutex_);
  std::uint64_t id = 0;
  while (id == 0) {
    id = ids_();
  }
  return id;
}

void DialogueAgent::serveConsole(ConsoleHandler handler) {
  console_ = std::move(handler);
}

void DialogueAgent::publishSealed(const SpeechAct& act, AgentId receiver,
                                  const std::string& publicKey) {
  capnp::MallocMessageBuilder message;
  seal(act, self_, publicKey, message);
  publisher_.publish<schema::SealedAct>(topicOf(receiver), message);
}

void DialogueAgent::send(const SpeechAct& act) {
  for (AgentId receiver : act.receivers) {
    const Peer* peer = peers_.find(receiver);
    if (peer == nullptr) {
      throw InputError("no peer with id " + receiver.toString() + " is known",
                       Location::ofElement(self_.name));
    }
    publishSealed(act, receiver, peer->publicKey);
  }
}

std::int64_t DialogueAgent::wallNow() const {
  return options_.wallClock ? options_.wallClock() : wallClockNs();
}

SpeechAct DialogueAgent::replyTo(const SpeechAct& request, Content content) {
  SpeechAct act;
  act.id = nextId();
  act.answers = request.id;
  act.sender = self_.id;
  act.receivers = {request.sender};
  act.performative = Performative::Inform;
  act.timeNs = wallNow();
  act.content = std::move(content);
  return act;
}

SpeechAct DialogueAgent::makeRequest(AgentId to, Performative performative, Content content) {
  SpeechAct act;
  act.id = nextId();
  act.sender = self_.id;
  act.receivers = {to};
  act.performative = performative;
  act.timeNs = wallNow();
  act.content = std::move(content);
  checkShape(act);
  return act;
}

std::future<SpeechAct> DialogueAgent::request(AgentId to, Performative performative,
                                              Content content, std::optional<Duration> timeout) {
  const SpeechAct act = makeRequest(to, performative, std::move(content));
  auto future = open_.open(act.id, timeout.value_or(options_.defaultTimeout));
  send(act);
  return future;
}

std::stop_token DialogueAgent::awaitReply(std::uint64_t requestId) {
  std::lock_guard lock(waitersMutex_);
  return waiters_[requestId].get_token();
}

void DialogueAgent::wakeWaiter(std::uint64_t requestId) {
  std::lock_guard lock(waitersMutex_);
  if (const auto it = waiters_.find(requestId); it != waiters_.end()) {
    it->second.request_stop();
  }
}

void DialogueAgent::forgetWaiter(std::uint64_t requestId) {
  std::lock_guard lock(waitersMutex_);
  waiters_.erase(requestId);
}

SpeechAct DialogueAgent::requestReliably(AgentId to, Performative performative, Content content,
                                         Duration timeout, Duration resend) {
  return resendReliably(makeRequest(to, performative, std::move(content)), timeout, resend);
}

SpeechAct DialogueAgent::resendReliably(const SpeechAct& act, Duration timeout, Duration resend) {
  const Location where = Location::ofElement(self_.name);
  if (resend <= Duration::zero()) {
    throw InputError("the resend interval must be positive", where);
  }
  if (act.sender != self_.id || act.answers != 0) {
    throw InputError("act " + std::to_string(act.id) + " is no request of " + self_.name +
                         (act.answers != 0 ? " (it answers act " + std::to_string(act.answers) + ")"
                                           : " (its sender is " + act.sender.toString() + ")"),
                     where);
  }
  checkShape(act);
  // Registered before the first send, so that no reply can come before its waiter.
  auto future = open_.open(act.id, timeout);
  const std::stop_token replied = awaitReply(act.id);
  struct Forget {
    DialogueAgent& agent;
    std::uint64_t id;
    ~Forget() { agent.forgetWaiter(id); }
  } forget{*this, act.id};
  const TimePoint deadline = clock_.now() + timeout;
  send(act);
  TimePoint resendAt = clock_.now() + resend;
  // Bounded by the timeout: the future is ready (reply or DialogueTimeout) by the deadline.
  // The receiver answers a resend with the reply it recorded, so resending never does harm.
  while (future.wait_for(Duration::zero()) != std::future_status::ready) {
    const TimePoint now = clock_.now();
    if (now >= deadline) {
      break;
    }
    if (now >= resendAt) {
      send(act);
      resendAt = now + resend;
    }
    clock_.sleepUntil(std::min(resendAt, deadline), replied);
  }
  return future.get();
}

void DialogueAgent::receive(const net::MessageInfo&, schema::SealedAct::Reader sealed) {
  Opened opened;
  try {
    opened = open(sealed, self_);
  } catch (const Error& e) {
    ++dropped_;
    log_.warn("dropped a speech act: {}", e.what());
    return;
  }
  const Peer* from = peers_.findByKey(opened.senderKey);
  const bool consoleRequest =
      opened.act.answers == 0 && std::holds_alternative<ConsoleRequest>(opened.act.content);
  if (from == nullptr && consoleRequest) {
    ++dropped_;
    log_.warn("refused a console request sealed by the unknown key {}", opened.senderKey);
    ConsoleReply refusal;
    refusal.error = "refused: your key " + opened.senderKey + " is not known to " + self_.name +
                    "; only its teachers may use its console";
    publishSealed(replyTo(opened.act, std::move(refusal)), opened.act.sender, opened.senderKey);
    return;
  }
  if (from == nullptr) {
    ++dropped_;
    log_.warn("dropped a speech act sealed by the unknown key {}", opened.senderKey);
    return;
  }
  const SpeechAct& act = opened.act;
  if (act.sender != from->id) {
    ++dropped_;
    log_.warn("dropped a speech act from {} claiming to be {}", from->name, act.sender.toString());
    return;
  }
  if (act.answers != 0) {
    receiveReply(act, *from);
    return;
  }
  if (!consoleRequest && manager_ == nullptr) {
    log_.info("{} from {} ignored: no knowledge base here", toString(act.performative), from->name);
    return;
  }
  try {
    answer(act, *from, consoleRequest);
  } catch (const Error& e) {
    log_.error("cannot answer {} {} from {}: {}", toString(act.performative), act.id, from->name,
               e.what());
  }
}

void DialogueAgent::receiveReply(const SpeechAct& reply, const Peer& from) {
  if (!admission_.admitReply(reply, from)) {
    return;
  }
  if (open_.resolve(reply)) {
    wakeWaiter(reply.answers);
    return;
  }
  // A reply is never answered: the dialogue it belongs to timed out, or never was ours.
  log_.debug("late or unknown reply {} to {} from {}", reply.id, reply.answers, from.name);
}

void DialogueAgent::answer(const SpeechAct& request, const Peer& from, bool consoleRequest) {
  Admission admission = admission_.admitRequest(request, from);
  switch (admission.verdict) {
    case Admission::Verdict::Stale:
      return;
    case Admission::Verdict::Duplicate:
      send(*admission.reply);
      return;
    case Admission::Verdict::RateLimited:
      if (consoleRequest) {
        ConsoleReply refusal;
        refusal.error = std::move(admission.reason);
        send(replyTo(request, std::move(refusal)));
      } else {
        send(replyTo(request, Status{false, std::move(admission.reason)}));
      }
      return;
    case Admission::Verdict::Admitted:
      break;
  }
  const SpeechAct reply = replyOf(request, from, consoleRequest);
  try {
    admission_.answered(request, from, reply);
  } catch (const Error& e) {
    // A reply its sender may act on must be in the log first, or a replay would be carried out
    // again after a restart. Unanswered, the sender resends.
    log_.error("cannot record the reply to {} {} from {}, so it is not sent: {}",
               toString(request.performative), request.id, from.name, e.what());
    return;
  }
  send(reply);
}

SpeechAct DialogueAgent::replyOf(const SpeechAct& request, const Peer& from, bool consoleRequest) {
  if (consoleRequest) {
    ConsoleReply reply;
    if (console_) {
      try {
        reply = console_(request, from);
      } catch (const Error& e) {
        reply.error = e.what();
      }
    } else {
      reply.error = "refused: " + self_.name + " serves no knowledge-base console";
    }
    return replyTo(request, std::move(reply));
  }
  return manager_->handle(request, from);
}

std::size_t DialogueAgent::askTeam(const std::string& templates, BeliefStore& beliefs,
                                   std::optional<Duration> timeout) {
  std::vector<std::pair<const Peer*, std::future<SpeechAct>>> asked;
  for (const auto& peer : peers_.peers()) {
    if (peer.role == PeerRole::Teammate) {
      asked.emplace_back(&peer,
                         request(peer.id, Performative::Query, FilterRequest{templates}, timeout));
    }
  }
  std::size_t answered = 0;
  for (auto& [peer, future] : asked) {
    try {
      const SpeechAct reply = future.get();
      const auto* answer = std::get_if<Answer>(&reply.content);
      if (answer == nullptr) {
        continue;
      }
      ++answered;
      // The teammate's clock says when it knew it; translate to our clock by the age of the act.
      const auto age = std::chrono::nanoseconds(wallNow() - reply.timeNs);
      const TimePoint knownAt = clock_.now() - std::max(age, std::chrono::nanoseconds(0));
      for (const auto& text : answer->inAll) {
        beliefs.told(Clingo::parse_term(text.c_str()), peer->id, knownAt);
      }
    } catch (const DialogueTimeout&) {
      log_.info("{} did not answer in time", peer->name);
    }
  }
  return answered;
}

}  // namespace knowteam::dialogue
