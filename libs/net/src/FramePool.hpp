#pragma once

#include <zmq.hpp>

#include <cstddef>
#include <memory>

#include "BufferPool.hpp"

namespace knowteam::net::detail {

// Reuses the buffers of large outgoing frames (a BufferPool of raw buffers): ZeroMQ hands a
// pooled buffer back through its free callback, on its I/O thread and possibly after the
// Publisher is gone, hence the shared pool.
class FramePool {
 public:
  static constexpr std::size_t kMinPooledBytes = 64 * 1024;
  static constexpr std::size_t kMaxIdleBuffers = 4;

  FramePool() : pool_(std::make_shared<BufferPool>(kMaxIdleBuffers, false)) {}

  // A message of exactly `size` bytes whose contents the caller overwrites.
  zmq::message_t make(std::size_t size);

 private:
  struct Lease {
    std::shared_ptr<BufferPool> pool;
    BufferPool::Buffer buffer;
  };
  static void release(void* data, void* hint);

  std::shared_ptr<BufferPool> pool_;
};

}  // namespace knowteam::net::detail
