#pragma once

#include <capnp/message.h>

#include <cstddef>
#include <memory>

namespace knowteam::net {

// Builders whose segment memory is reused, for sending large messages one after another with
// Publisher::publish(topic, std::unique_ptr<capnp::MessageBuilder>): a fresh multi-megabyte
// allocation per message costs page faults (and glibc maps and unmaps blocks from 128 KiB on),
// more than building the message. A builder from make() takes zeroed buffers from the pool and,
// when destroyed (on any thread: ZeroMQ's I/O thread destroys builders it sent), zeroes the words
// it used and gives the buffers back. The pool's buffers live as long as the pool or a builder
// from it, whichever is last. Thread-safe.
class MessagePool {
 public:
  explicit MessagePool(std::size_t maxIdleBuffers = 8);
  ~MessagePool();
  MessagePool(const MessagePool&) = delete;
  MessagePool& operator=(const MessagePool&) = delete;

  // A builder whose first segment has at least firstSegmentWords; later segments grow like
  // capnp::MallocMessageBuilder's (each at least as large as all before it).
  std::unique_ptr<capnp::MessageBuilder> make(
      std::size_t firstSegmentWords = capnp::SUGGESTED_FIRST_SEGMENT_WORDS);

  std::size_t idleBuffers() const;

  struct State;

 private:
  std::shared_ptr<State> state_;
};

}  // namespace knowteam::net
