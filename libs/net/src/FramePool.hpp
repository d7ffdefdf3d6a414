#pragma once

#include <zmq.hpp>

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

namespace knowteam::net::detail {

// Reuses the buffers of large outgoing frames. A fresh multi-megabyte allocation costs a page
// fault per 4 KiB page each time it is first written, which for large messages costs more than
// the copy into it; ZeroMQ hands a pooled buffer back through its free callback (on its I/O
// thread, possibly after the Publisher is gone, hence the shared state).
class FramePool {
 public:
  static constexpr std::size_t kMinPooledBytes = 64 * 1024;
  static constexpr std::size_t kMaxIdleBuffers = 4;

  FramePool() : state_(std::make_shared<State>()) {}

  // A message of exactly `size` bytes whose contents the caller overwrites.
  zmq::message_t make(std::size_t size);

 private:
  struct Buffer {
    std::unique_ptr<std::byte[]> data;
    std::size_t capacity = 0;
  };
  struct State {
    std::mutex mutex;
    std::vector<Buffer> idle;
  };
  struct Lease {
    std::shared_ptr<State> state;
    Buffer buffer;
  };
  static void release(void* data, void* hint);

  std::shared_ptr<State> state_;
};

}  // namespace knowteam::net::detail
