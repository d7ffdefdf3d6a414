#pragma once

#include <capnp/message.h>
#include <zmq.hpp>

#include <memory>

namespace knowteam::net::detail {

// A ZeroMQ frame that references `words` (a segment of `owner`) instead of copying them. ZeroMQ
// calls back when it is done with the frame (on its I/O thread, or on an inproc receiver's
// thread, possibly after the Publisher is gone); the owner dies when its last frame is done.
zmq::message_t referenceSegment(kj::ArrayPtr<const capnp::word> words,
                                const std::shared_ptr<const capnp::MessageBuilder>& owner);

}  // namespace knowteam::net::detail
