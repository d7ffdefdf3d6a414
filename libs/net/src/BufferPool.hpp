#pragma once

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <vector>

namespace knowteam::net::detail {

// Idle buffers of large messages, for reuse: a fresh multi-megabyte allocation costs a page fault
// per 4 KiB page when first written (and glibc maps and unmaps blocks from 128 KiB on), more than
// the message's own copy. Buffers are handed back from any thread (ZeroMQ's I/O thread frees
// what it sent), so the pool is thread-safe and its users keep it in a shared_ptr.
// FramePool takes raw buffers for outgoing frames; MessagePool zeroed ones for Cap'n Proto
// builders (`zeroed`: new buffers come zeroed and given-back ones are zeroed where written).
class BufferPool {
 public:
  struct Free {
    void operator()(std::byte* data) const { std::free(data); }
  };
  struct Buffer {
    std::unique_ptr<std::byte, Free> data;
    std::size_t capacity = 0;  // bytes
  };

  BufferPool(std::size_t maxIdle, bool zeroed) : maxIdle_(maxIdle), zeroed_(zeroed) {}

  // The smallest idle buffer of at least `bytes`, or a new one (its size rounded up to a power
  // of two, so that messages of similar sizes reuse one another's buffers).
  Buffer take(std::size_t bytes);
  // Back into the pool; of a zeroed pool's buffer, the first `written` bytes are zeroed. A full
  // pool keeps its largest buffers: those are the ones that are expensive to allocate.
  void give(Buffer buffer, std::size_t written);
  std::size_t idle() const;

 private:
  mutable std::mutex mutex_;
  std::vector<Buffer> idle_;
  const std::size_t maxIdle_;
  const bool zeroed_;
};

}  // namespace knowteam::net::detail
