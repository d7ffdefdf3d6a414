#include "FramePool.hpp"

#include <algorithm>
#include <bit>

namespace knowteam::net::detail {

zmq::message_t FramePool::make(std::size_t size) {
  if (size < kMinPooledBytes) {
    return zmq::message_t(size);
  }
  Buffer buffer;
  {
    std::lock_guard lock(state_->mutex);
    auto& idle = state_->idle;
    const auto fit =
        std::find_if(idle.begin(), idle.end(), [&](const Buffer& b) { return b.capacity >= size; });
    if (fit != idle.end()) {
      buffer = std::move(*fit);
      idle.erase(fit);
    }
  }
  if (!buffer.data) {
    buffer.capacity = std::bit_ceil(size);
    buffer.data = std::make_unique_for_overwrite<std::byte[]>(buffer.capacity);
  }
  // ZeroMQ's C API takes ownership through a raw hint pointer; release() takes it back.
  auto lease = std::make_unique<Lease>(Lease{state_, std::move(buffer)});
  void* data = lease->buffer.data.get();
  return zmq::message_t(data, size, &FramePool::release, lease.release());
}

void FramePool::release(void* /*data*/, void* hint) {
  std::unique_ptr<Lease> lease(static_cast<Lease*>(hint));
  std::lock_guard lock(lease->state->mutex);
  auto& idle = lease->state->idle;
  if (idle.size() < kMaxIdleBuffers) {
    idle.push_back(std::move(lease->buffer));
  }
}

}  // namespace knowteam::net::detail
