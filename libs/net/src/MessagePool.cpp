#include "knowteam/net/MessagePool.hpp"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <new>
#include <vector>

namespace knowteam::net {

namespace {

struct FreeWords {
  void operator()(capnp::word* words) const { std::free(words); }
};

struct Buffer {
  std::unique_ptr<capnp::word, FreeWords> words;
  std::size_t capacity = 0;  // in words
};

}  // namespace

struct MessagePool::State {
  explicit State(std::size_t maxIdle) : maxIdleBuffers(maxIdle) {}
  std::mutex mutex;
  std::vector<Buffer> idle;
  std::size_t maxIdleBuffers;

  // The smallest idle buffer of at least `words`, or a new zeroed one.
  Buffer take(std::size_t words) {
    {
      std::lock_guard lock(mutex);
      auto best = idle.end();
      for (auto it = idle.begin(); it != idle.end(); ++it) {
        if (it->capacity >= words && (best == idle.end() || it->capacity < best->capacity)) {
          best = it;
        }
      }
      if (best != idle.end()) {
        Buffer b = std::move(*best);
        idle.erase(best);
        return b;
      }
    }
    // Rounded up so that messages of similar sizes reuse one another's buffers. calloc: fresh
    // memory from the system is known to be zero and is not written twice.
    const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(words, 64));
    auto* memory = static_cast<capnp::word*>(std::calloc(capacity, sizeof(capnp::word)));
    if (memory == nullptr) {
      throw std::bad_alloc();
    }
    return Buffer{std::unique_ptr<capnp::word, FreeWords>(memory), capacity};
  }

  // `used` words at the start of the buffer were written; they are zeroed before reuse.
  void give(Buffer buffer, std::size_t used) {
    std::memset(buffer.words.get(), 0, std::min(used, buffer.capacity) * sizeof(capnp::word));
    std::lock_guard lock(mutex);
    if (idle.size() < maxIdleBuffers) {
      idle.push_back(std::move(buffer));
      return;
    }
    // Keeps the largest buffers: those are the ones that are expensive to allocate.
    auto smallest =
        std::min_element(idle.begin(), idle.end(),
                         [](const Buffer& a, const Buffer& b) { return a.capacity < b.capacity; });
    if (smallest->capacity < buffer.capacity) {
      *smallest = std::move(buffer);
    }
  }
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
      const std::size_t used = i < segments.size() ? segments[i].size() : buffers_[i].capacity;
      pool_->give(std::move(buffers_[i]), used);
    }
  }

  kj::ArrayPtr<capnp::word> allocateSegment(unsigned minimumSize) override {
    const std::size_t words = std::max<std::size_t>(minimumSize, nextWords_);
    Buffer buffer = pool_->take(words);
    // capnp's segment sizes are 29-bit word counts.
    const std::size_t capacity = std::min<std::size_t>(buffer.capacity, (1u << 29) - 1);
    const kj::ArrayPtr<capnp::word> segment(buffer.words.get(), capacity);
    buffers_.push_back(std::move(buffer));
    allocated_ += capacity;
    nextWords_ = allocated_;  // grows heuristically, as MallocMessageBuilder does
    return segment;
  }

 private:
  std::shared_ptr<MessagePool::State> pool_;
  std::vector<Buffer> buffers_;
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
  std::lock_guard lock(state_->mutex);
  return state_->idle.size();
}

}  // namespace knowteam::net
