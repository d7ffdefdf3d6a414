#include "knowteam/net/Subscriber.hpp"

#include <fmt/format.h>

#include "Sockets.hpp"
#include "TsanHandOff.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/net/Envelope.hpp"

namespace knowteam::net {

namespace {

constexpr std::size_t kMaxTrackedSenders = 4096;

std::string exactFilter(std::string_view topic) {
  checkTopic(topic);
  std::string filter(topic);
  filter.push_back('\0');
  return filter;
}

}  // namespace

Subscriber::Subscriber(Context& context, SubscriberOptions options)
    : options_(std::move(options)),
      context_(context),
      socket_(context.zmq(), zmq::socket_type::sub),
      decoder_(DecodeLimits{options_.maxMessageBytes}) {
  socket_.set(zmq::sockopt::rcvhwm, options_.receiveQueueLimit);
  socket_.set(zmq::sockopt::linger, 0);
  socket_.set(zmq::sockopt::rate, options_.multicastRateKbps);
  if (options_.curveTeamKey) {
    detail::makeCurveClient(socket_, *options_.curveTeamKey);
  }
}

Subscriber::~Subscriber() {
  stop();
}

void Subscriber::onSocket(std::function<void()> command) {
  std::unique_lock lock(mutex_);
  if (!thread_.joinable()) {
    command();
    return;
  }
  if (stopRequested_) {
    throw StateError("the subscriber is stopping", Location::ofElement(options_.name));
  }
  std::packaged_task<void()> task(std::move(command));
  auto done = task.get_future();
  commands_.push_back(std::move(task));
  wakeSender_->send(zmq::message_t(), zmq::send_flags::dontwait);
  lock.unlock();
  done.get();  // rethrows what the command threw
}

std::string Subscriber::bind(std::string_view address) {
  std::string endpoint;
  onSocket(
      [&] { endpoint = detail::bindChecked(socket_, address, options_.curveTeamKey.has_value()); });
  std::lock_guard lock(mutex_);
  addresses_.push_back(endpoint);
  return endpoint;
}

void Subscriber::connect(std::string_view address) {
  onSocket([&] { detail::connectChecked(socket_, address, options_.curveTeamKey.has_value()); });
  std::lock_guard lock(mutex_);
  addresses_.emplace_back(address);
}

void Subscriber::subscribe(std::string_view topic) {
  const std::string filter = exactFilter(topic);
  onSocket([&] { socket_.set(zmq::sockopt::subscribe, filter); });
}

void Subscriber::unsubscribe(std::string_view topic) {
  const std::string filter = exactFilter(topic);
  onSocket([&] { socket_.set(zmq::sockopt::unsubscribe, filter); });
}

void Subscriber::subscribeAll() {
  onSocket([&] { socket_.set(zmq::sockopt::subscribe, std::string_view()); });
}

void Subscriber::requireStopped(const char* what) const {
  if (thread_.joinable()) {
    throw StateError(std::string(what) + " is not allowed while the receive thread runs",
                     Location::ofElement(options_.name));
  }
}

void Subscriber::onSchema(std::uint64_t schemaId, RawHandler handler) {
  requireStopped("registering a handler");
  handlers_[schemaId] = std::move(handler);
}

void Subscriber::onOtherTypes(RawHandler handler) {
  requireStopped("registering a handler");
  otherTypes_ = std::move(handler);
}

void Subscriber::start() {
  std::lock_guard lock(mutex_);
  if (thread_.joinable()) {
    return;
  }
  // A PAIR over inproc wakes the receive thread for commands and for stop(), so it can block in
  // zmq_poll without a timeout.
  const std::string wakeAddress =
      fmt::format("inproc://knowteam-subscriber-wake-{}", static_cast<void*>(this));
  wakeReceiver_.emplace(context_.zmq(), zmq::socket_type::pair);
  wakeReceiver_->set(zmq::sockopt::linger, 0);
  wakeReceiver_->bind(wakeAddress);
  wakeSender_.emplace(context_.zmq(), zmq::socket_type::pair);
  wakeSender_->set(zmq::sockopt::linger, 0);
  wakeSender_->connect(wakeAddress);
  stopRequested_ = false;
  thread_ = std::thread([this] { receiveLoop(); });
}

void Subscriber::stop() {
  {
    std::lock_guard lock(mutex_);
    if (!thread_.joinable()) {
      return;
    }
    stopRequested_ = true;
    wakeSender_->send(zmq::message_t(), zmq::send_flags::dontwait);
  }
  thread_.join();
  std::lock_guard lock(mutex_);
  thread_ = std::thread();
  wakeSender_.reset();
  wakeReceiver_.reset();
}

void Subscriber::receiveLoop() {
  zmq::pollitem_t items[] = {{socket_.handle(), 0, ZMQ_POLLIN, 0},
                             {wakeReceiver_->handle(), 0, ZMQ_POLLIN, 0}};
  try {
    while (true) {
      try {
        zmq::poll(items, 2, std::chrono::milliseconds(-1));
      } catch (const zmq::error_t& e) {
        if (e.num() == EINTR) {
          continue;
        }
        throw;
      }
      if ((items[1].revents & ZMQ_POLLIN) != 0) {
        zmq::message_t ignored;
        while (wakeReceiver_->recv(ignored, zmq::recv_flags::dontwait)) {
        }
        std::vector<std::packaged_task<void()>> commands;
        {
          std::lock_guard lock(mutex_);
          commands.swap(commands_);
        }
        for (auto& command : commands) {
          command();  // a packaged_task hands its exception to the waiting caller
        }
        if (stopRequested_) {
          return;
        }
      }
      if ((items[0].revents & ZMQ_POLLIN) != 0) {
        drain(1000);
      }
    }
  } catch (const zmq::error_t& e) {
    if (e.num() != ETERM) {
      options_.logger.error("{}: receive thread stopped: {}", options_.name, e.what());
    }
  }
}

std::size_t Subscriber::poll(std::chrono::milliseconds timeout, std::size_t maxMessages) {
  requireStopped("poll()");
  zmq::pollitem_t items[] = {{socket_.handle(), 0, ZMQ_POLLIN, 0}};
  try {
    zmq::poll(items, 1, timeout);
  } catch (const zmq::error_t& e) {
    if (e.num() != EINTR) {
      throw SystemError(std::string("poll failed: ") + e.what(),
                        Location::ofElement(options_.name));
    }
  }
  return drain(maxMessages);
}

std::size_t Subscriber::drain(std::size_t maxMessages) {
  std::size_t taken = 0;
  std::vector<zmq::message_t> frames(1);
  std::size_t count = 0;
  bool tooMany = false;
  while (taken < maxMessages && receive(frames, count, tooMany)) {
    ++taken;
    if (tooMany) {
      drop(DropReason::Corrupt,
           fmt::format("a message of more than {} frames", Envelope::kMaxSegments + 1));
      continue;
    }
    detail::handOffAcquire();
    handle(std::span<const zmq::message_t>(frames.data(), count));
    // ZeroMQ takes in that a publisher which had nothing has messages again only when it
    // processes its commands: when a receive finds nothing, or every 100th message. Asking for
    // the socket's events processes them now, so a quiet peer's message is not kept waiting
    // behind up to 100 of each busy peer's.
    int events = 0;
    std::size_t length = sizeof events;
    zmq_getsockopt(socket_.handle(), ZMQ_EVENTS, &events, &length);
  }
  return taken;
}

// Takes the frames of one message into frames[0..count); false when none waits. A message with
// more frames than a segmented envelope can have is taken whole (the extra frames discarded) and
// tooMany set.
bool Subscriber::receive(std::vector<zmq::message_t>& frames, std::size_t& count, bool& tooMany) {
  constexpr std::size_t kMaxFrames = Envelope::kMaxSegments + 1;
  count = 0;
  tooMany = false;
  zmq::message_t discarded;
  while (true) {
    zmq::message_t& into = count < kMaxFrames ? frames[count] : discarded;
    zmq::recv_result_t got;
    try {
      got = socket_.recv(into, zmq::recv_flags::dontwait);
    } catch (const zmq::error_t& e) {
      if (e.num() == EINTR) {
        continue;
      }
      throw;
    }
    if (!got) {
      // Only before the first frame: ZeroMQ delivers every part of a message at once.
      return count > 0;
    }
    counters_.bytes += into.size();
    const bool more = into.more();
    if (count < kMaxFrames) {
      ++count;
    } else {
      tooMany = true;
    }
    if (!more) {
      return true;
    }
    if (count < kMaxFrames && frames.size() == count) {
      frames.emplace_back();
    }
  }
}

void Subscriber::handle(std::span<const zmq::message_t> frames) {
  frameViews_.clear();
  for (const auto& frame : frames) {
    frameViews_.emplace_back(static_cast<const std::byte*>(frame.data()), frame.size());
  }
  if (auto failure = decoder_.decodeFrames(frameViews_, decoded_)) {
    drop(failure->reason, failure->detail);
    return;
  }
  const Envelope& envelope = decoded_.envelope();
  trackSequence(envelope.senderId, envelope.sequence);

  const RawHandler* handler = nullptr;
  if (const auto it = handlers_.find(envelope.schemaId); it != handlers_.end()) {
    handler = &it->second;
  } else if (otherTypes_) {
    handler = &otherTypes_;
  } else {
    drop(DropReason::UnknownType, fmt::format("no handler for schema id {:#018x} (topic '{}')",
                                              envelope.schemaId, envelope.topic));
    return;
  }
  const MessageInfo info{envelope.topic,    envelope.schemaId,     envelope.senderId,
                         envelope.sequence, decoded_.frameBytes(), !decoded_.copied(),
                         frames.size()};
  try {
    (*handler)(info, decoded_.reader());
  } catch (const kj::Exception& e) {
    drop(DropReason::Corrupt, e.getDescription().cStr());
    return;
  } catch (const std::exception& e) {
    drop(DropReason::HandlerFailed, fmt::format("topic '{}': {}", envelope.topic, e.what()));
    return;
  }
  ++counters_.received;
  ++(decoded_.copied() ? counters_.copied : counters_.zeroCopy);
  counters_.copiedBytes += decoded_.copiedBytes();
}

void Subscriber::drop(DropReason reason, const std::string& detail) {
  const auto index = static_cast<std::size_t>(reason);
  ++counters_.dropped;
  ++counters_.droppedBy[index];
  if (!counters_.logged[index].exchange(true)) {
    options_.logger.warn(
        "{}: dropped a message ({}): {}; later drops of this kind are only counted", options_.name,
        toString(reason), detail);
  }
}

void Subscriber::trackSequence(std::uint64_t senderId, std::uint64_t sequence) {
  auto it = lastSequence_.find(senderId);
  if (it == lastSequence_.end()) {
    if (lastSequence_.size() >= kMaxTrackedSenders) {
      lastSequence_.clear();  // bounded memory against senders that come and go
    }
    lastSequence_.emplace(senderId, sequence);
    return;
  }
  if (sequence > it->second + 1) {
    counters_.lost += sequence - it->second - 1;
  }
  if (sequence > it->second) {
    it->second = sequence;
  }
}

SubscriberCounters Subscriber::counters() const {
  SubscriberCounters c;
  c.received = counters_.received.load();
  c.dropped = counters_.dropped.load();
  c.bytes = counters_.bytes.load();
  c.lost = counters_.lost.load();
  c.zeroCopy = counters_.zeroCopy.load();
  c.copied = counters_.copied.load();
  c.copiedBytes = counters_.copiedBytes.load();
  for (std::size_t i = 0; i < kDropReasonCount; ++i) {
    c.droppedBy[i] = counters_.droppedBy[i].load();
  }
  return c;
}

std::vector<std::string> Subscriber::addresses() const {
  std::lock_guard lock(mutex_);
  return addresses_;
}

}  // namespace knowteam::net
