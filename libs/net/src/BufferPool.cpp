#include "BufferPool.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <new>

namespace knowteam::net::detail {

BufferPool::Buffer BufferPool::take(std::size_t bytes) {
  {
    std::lock_guard lock(mutex_);
    auto best = idle_.end();
    for (auto it = idle_.begin(); it != idle_.end(); ++it) {
      if (it->capacity >= bytes && (best == idle_.end() || it->capacity < best->capacity)) {
        best = it;
      }
    }
    if (best != idle_.end()) {
      Buffer b = std::move(*best);
      idle_.erase(best);
      return b;
    }
  }
  const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(bytes, 512));
  // calloc: fresh memory from the system is known to be zero and is not written twice.
  void* memory = zeroed_ ? std::calloc(capacity, 1) : std::malloc(capacity);
  if (memory == nullptr) {
    throw std::bad_alloc();
  }
  return Buffer{std::unique_ptr<std::byte, Free>(static_cast<std::byte*>(memory)), capacity};
}

void BufferPool::give(Buffer buffer, std::size_t written) {
  if (zeroed_) {
    std::memset(buffer.data.get(), 0, std::min(written, buffer.capacity));
  }
  std::lock_guard lock(mutex_);
  if (idle_.size() < maxIdle_) {
    idle_.push_back(std::move(buffer));
    return;
  }
  auto smallest =
      std::min_element(idle_.begin(), idle_.end(),
                       [](const Buffer& a, const Buffer& b) { return a.capacity < b.capacity; });
  if (smallest != idle_.end() && smallest->capacity < buffer.capacity) {
    *smallest = std::move(buffer);
  }
}

std::size_t BufferPool::idle() const {
  std::lock_guard lock(mutex_);
  return idle_.size();
}

}  // namespace knowteam::net::detail
