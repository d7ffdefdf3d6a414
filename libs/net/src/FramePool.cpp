#include "FramePool.hpp"

namespace knowteam::net::detail {

zmq::message_t FramePool::make(std::size_t size) {
  if (size < kMinPooledBytes) {
    return zmq::message_t(size);
  }
  // ZeroMQ's C API takes ownership through a raw hint pointer; release() takes it back.
  auto lease = std::make_unique<Lease>(Lease{pool_, pool_->take(size)});
  void* data = lease->buffer.data.get();
  zmq::message_t frame(data, size, &FramePool::release, lease.get());
  (void)lease.release();  // the frame owns it now (the constructor throws before taking it)
  return frame;
}

void FramePool::release(void* /*data*/, void* hint) {
  std::unique_ptr<Lease> lease(static_cast<Lease*>(hint));
  lease->pool->give(std::move(lease->buffer), 0);
}

}  // namespace knowteam::net::detail
