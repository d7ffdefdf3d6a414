#include "knowteam/net/MessagePool.hpp"

#include <algorithm>
#include <vector>

#include "BufferPool.hpp"

namespace knowteam::net {

struct MessagePool::State {
  explicit State(std::size_t maxIdle) : buffers(maxIdle, true) {}
  detail::BufferPool buffers;  // zeroed: Cap'n Proto builds only into zeroed memory
};

namespace {

class PooledMessageBuilder final : public capnp::MessageBuilder {
 public:
  PooledMessageBuilder(std::shared_ptr<MessagePool::State> pool, std::size_t firstSegmentWords)
      : pool_(std::move(pool)), nextWords_(std::max<std::size_t>(firstSegmentWords, 1)) {}

  ~PooledMessageBuilder() noexcept(false) override {
    // Segment i is the i-th buffer handed out; only the words it used need zeroing.
    const auto segments = getSegmentsForOutput();
    for (std::size_t i = 0; i < buffers_.size(); ++i) {
      const std::size_t used =
          i < segments.size() ? segments[i].size() * sizeof(capnp::word) : buffers_[i].capacity;
      pool_->buffers.give(std::move(buffers_[i]), used);
    }
  }

  kj::ArrayPtr<capnp::word> allocateSegment(unsigned minimumSize) override {
    const std::size_t words = std::max<std::size_t>(minimumSize, nextWords_);
    detail::BufferPool::Buffer buffer = pool_->buffers.take(words * sizeof(capnp::word));
    // capnp's segment sizes are 29-bit word counts.
    const std::size_t capacity =
        std::min<std::size_t>(buffer.capacity / sizeof(capnp::word), (1u << 29) - 1);
    const kj::ArrayPtr<capnp::word> segment(reinterpret_cast<capnp::word*>(buffer.data.get()),
                                            capacity);
    buffers_.push_back(std::move(buffer));
    allocated_ += capacity;
    nextWords_ = allocated_;  // grows heuristically, as MallocMessageBuilder does
    return segment;
  }

 private:
  std::shared_ptr<MessagePool::State> pool_;
  std::vector<detail::BufferPool::Buffer> buffers_;
  std::size_t nextWords_;
  std::size_t allocated_ = 0;
};

}  // namespace

MessagePool::MessagePool(std::size_t maxIdleBuffers)
    : state_(std::make_shared<State>(maxIdleBuffers)) {}

MessagePool::~MessagePool() = default;

std::unique_ptr<capnp::MessageBuilder> MessagePool::make(std::size_t firstSegmentWords) {
  return std::make_unique<PooledMessageBuilder>(state_, firstSegmentWords);
}

std::size_t MessagePool::idleBuffers() const {
  return state_->buffers.idle();
}

}  // namespace knowteam::net
