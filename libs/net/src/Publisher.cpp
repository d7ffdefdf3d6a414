#include "knowteam/net/Publisher.hpp"

#include <fmt/format.h>

#include <random>

#include "FramePool.hpp"
#include "SegmentFrames.hpp"
#include "Sockets.hpp"
#include "TsanHandOff.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/net/Envelope.hpp"

namespace knowteam::net {

namespace {

std::uint64_t randomSenderId() {
  std::random_device device;
  return (static_cast<std::uint64_t>(device()) << 32) ^ device();
}

}  // namespace

Publisher::Publisher(Context& context, PublisherOptions options)
    : options_(std::move(options)),
      socket_(context.zmq(), zmq::socket_type::pub),
      senderId_(randomSenderId()),
      frames_(std::make_unique<detail::FramePool>()) {
  socket_.set(zmq::sockopt::sndhwm, options_.sendQueueLimit);
  socket_.set(zmq::sockopt::linger, options_.lingerMs);
  socket_.set(zmq::sockopt::rate, options_.multicastRateKbps);
  if (options_.curveTeamKey) {
    detail::makeCurveServer(context, socket_, *options_.curveTeamKey);
  }
}

Publisher::~Publisher() = default;

std::string Publisher::bind(std::string_view address) {
  std::lock_guard lock(mutex_);
  std::string endpoint = detail::bindChecked(socket_, address, options_.curveTeamKey.has_value());
  addresses_.push_back(endpoint);
  return endpoint;
}

void Publisher::connect(std::string_view address) {
  std::lock_guard lock(mutex_);
  detail::connectChecked(socket_, address, options_.curveTeamKey.has_value());
  addresses_.emplace_back(address);
}

void Publisher::refuseIfOversized(std::string_view topic, std::size_t size) {
  if (size > options_.maxMessageBytes) {
    ++counters_.dropped;
    throw InputError(fmt::format("message of {} bytes is larger than the publisher's limit of {} "
                                 "(PublisherOptions::maxMessageBytes)",
                                 size, options_.maxMessageBytes),
                     Location::ofElement(options_.name + " topic '" + std::string(topic) + "'"));
  }
}

void Publisher::publishAs(std::string_view topic, std::uint64_t schemaId,
                          capnp::MessageBuilder& message) {
  checkTopic(topic);
  const std::size_t size = encodedSize(topic, message);
  std::lock_guard lock(mutex_);
  refuseIfOversized(topic, size);
  zmq::message_t frame = frames_->make(size);
  encodeEnvelope(Envelope{topic, schemaId, senderId_, ++sequence_}, message,
                 std::span(static_cast<std::byte*>(frame.data()), size));
  // PUB never blocks: a subscriber whose queue is full misses the message (its sequence gap
  // counts it as lost); EAGAIN only comes when ZeroMQ cannot take it at all.
  detail::handOffRelease();
  if (socket_.send(frame, zmq::send_flags::dontwait)) {
    ++counters_.sent;
    counters_.bytes += size;
  } else {
    ++counters_.dropped;
  }
}

void Publisher::publishAs(std::string_view topic, std::uint64_t schemaId,
                          std::unique_ptr<capnp::MessageBuilder> message) {
  if (!message) {
    throw InputError("publish() was given no message (a null pointer)",
                     Location::ofElement(options_.name + " topic '" + std::string(topic) + "'"));
  }
  checkTopic(topic);
  const Segments segments = message->getSegmentsForOutput();
  std::size_t words = 0;
  for (const auto& segment : segments) {
    words += segment.size();
  }
  const std::size_t headBytes = segmentedHeadSize(topic, segments.size());
  const std::size_t size = headBytes + words * sizeof(capnp::word);
  if (size < options_.zeroCopyMinBytes || segments.size() == 0 ||
      segments.size() > Envelope::kMaxSegments) {
    publishAs(topic, schemaId, *message);
    return;
  }
  const std::shared_ptr<const capnp::MessageBuilder> owner(std::move(message));
  std::lock_guard lock(mutex_);
  refuseIfOversized(topic, size);
  std::vector<zmq::message_t> frames;
  frames.reserve(segments.size() + 1);
  frames.emplace_back(headBytes);
  encodeSegmentedHead(Envelope{topic, schemaId, senderId_, ++sequence_}, segments,
                      std::span(static_cast<std::byte*>(frames[0].data()), headBytes));
  for (const auto& segment : segments) {
    frames.push_back(detail::referenceSegment(segment, owner));
  }
  // A PUB socket takes every part of a message it took the first of.
  detail::handOffRelease();
  bool sent = true;
  for (std::size_t i = 0; i < frames.size() && sent; ++i) {
    const auto flags = i + 1 < frames.size() ? zmq::send_flags::dontwait | zmq::send_flags::sndmore
                                             : zmq::send_flags::dontwait;
    sent = socket_.send(frames[i], flags).has_value();
  }
  if (sent) {
    ++counters_.sent;
    counters_.bytes += size;
  } else {
    ++counters_.dropped;
  }
}

PublisherCounters Publisher::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

std::vector<std::string> Publisher::addresses() const {
  std::lock_guard lock(mutex_);
  return addresses_;
}

}  // namespace knowteam::net
