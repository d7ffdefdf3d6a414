#include "SegmentFrames.hpp"

namespace knowteam::net::detail {
namespace {

using Owner = std::shared_ptr<const capnp::MessageBuilder>;

void releaseSegment(void* /*data*/, void* hint) {
  // ZeroMQ's C API carries the owner through a raw hint pointer; this takes it back.
  std::unique_ptr<Owner> owner(static_cast<Owner*>(hint));
}

}  // namespace

zmq::message_t referenceSegment(kj::ArrayPtr<const capnp::word> words, const Owner& owner) {
  if (words.size() == 0) {
    return zmq::message_t();
  }
  auto hint = std::make_unique<Owner>(owner);
  // ZeroMQ only reads the data of a frame it sends; its API is not const-correct.
  void* data = const_cast<capnp::word*>(words.begin());
  zmq::message_t frame(data, words.size() * sizeof(capnp::word), &releaseSegment, hint.get());
  (void)hint.release();  // the frame owns it now (the constructor throws before taking it)
  return frame;
}

}  // namespace knowteam::net::detail
