#pragma once

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <typeinfo>
#include <utility>
#include <vector>

#include "knowteam/core/Clock.hpp"
#include "knowteam/core/RingBuffer.hpp"
#include "knowteam/core/Time.hpp"

namespace knowteam::worldmodel {

namespace detail {
std::string demangle(const char* mangled);
}  // namespace detail

// The name of a buffer's value type in messages. Plugins may specialise it for nicer names.
template <class T>
struct ValueTypeName {
  static std::string get() { return detail::demangle(typeid(T).name()); }
};
template <>
struct ValueTypeName<nlohmann::json> {
  static std::string get() { return "json"; }
};

// What the processing graph knows of every buffer, whatever its value type: its name, the type's
// name, and a version that counts the values added (a node triggered by new input compares it).
class BufferBase {
 public:
  BufferBase(std::string name, std::string valueType, std::size_t capacity, Duration maxAge);
  virtual ~BufferBase() = default;
  BufferBase(const BufferBase&) = delete;
  BufferBase& operator=(const BufferBase&) = delete;

  const std::string& name() const { return name_; }
  const std::string& valueType() const { return valueType_; }
  std::size_t capacity() const { return capacity_; }
  // Zero: entries never expire.
  Duration maxAge() const { return maxAge_; }
  // Increments with every add; 0 before the first.
  std::uint64_t version() const { return version_.load(std::memory_order_acquire); }
  virtual std::size_t size() const = 0;

  // Called after every add, on the adding thread, outside the buffer's lock. Set once, before the
  // buffer is shared (the world model does it when it creates the buffer).
  void setAddListener(std::function<void(const BufferBase&)> listener) {
    listener_ = std::move(listener);
  }

 protected:
  void added() {
    version_.fetch_add(1, std::memory_order_acq_rel);
    if (listener_) {
      listener_(*this);
    }
  }

 private:
  std::string name_;
  std::string valueType_;
  std::size_t capacity_;
  Duration maxAge_;
  std::atomic<std::uint64_t> version_{0};
  std::function<void(const BufferBase&)> listener_;
};

// An information buffer (thesis §5.2): the newest `capacity` values of one kind, each stamped
// with the time it was added, valid while younger than `maxAge` on the agent's Clock. Any thread
// may add (plugins, perception callbacks) while others read: every call takes the buffer's lock
// and readers get copies. "Newest" means most recently added; a buffer never reorders.
template <class T>
class Buffer final : public BufferBase {
 public:
  using Entry = typename RingBuffer<T>::Entry;

  // Throws InputError naming the buffer for capacity 0 or a negative maxAge.
  Buffer(std::string name, std::size_t capacity, Duration maxAge, const Clock& clock)
      : BufferBase(std::move(name), ValueTypeName<T>::get(), capacity, maxAge),
        clock_(clock),
        ring_(capacity, maxAge) {}

  void add(T value) { add(clock_.now(), std::move(value)); }
  void add(TimePoint time, T value) {
    {
      std::lock_guard lock(mutex_);
      ring_.add(time, std::move(value));
    }
    added();
  }

  std::size_t size() const override {
    std::lock_guard lock(mutex_);
    return ring_.size();
  }
  // The most recently added entry, valid or not.
  std::optional<Entry> newest() const {
    std::lock_guard lock(mutex_);
    return ring_.empty() ? std::nullopt : std::optional<Entry>(ring_.at(0));
  }
  // The most recently added entry if it is still valid now.
  std::optional<Entry> newestValid() const {
    const TimePoint now = clock_.now();
    std::lock_guard lock(mutex_);
    const Entry* e = ring_.newestValid(now);
    return e ? std::optional<Entry>(*e) : std::nullopt;
  }
  std::optional<T> newestValidValue() const {
    auto e = newestValid();
    return e ? std::optional<T>(std::move(e->value)) : std::nullopt;
  }
  // Every entry valid now, newest first.
  std::vector<Entry> validEntries() const { return validEntries(clock_.now()); }
  std::vector<Entry> validEntries(TimePoint now) const {
    std::lock_guard lock(mutex_);
    std::vector<Entry> out;
    for (std::size_t i = 0; i < ring_.size(); ++i) {
      if (ring_.isValid(ring_.at(i), now)) {
        out.push_back(ring_.at(i));
      }
    }
    return out;
  }
  // Every entry, valid or not, newest first.
  std::vector<Entry> entries() const {
    std::lock_guard lock(mutex_);
    std::vector<Entry> out;
    out.reserve(ring_.size());
    for (std::size_t i = 0; i < ring_.size(); ++i) {
      out.push_back(ring_.at(i));
    }
    return out;
  }
  void clear() {
    std::lock_guard lock(mutex_);
    ring_.clear();
  }

 private:
  const Clock& clock_;
  mutable std::mutex mutex_;
  RingBuffer<T> ring_;
};

// The buffer as a Buffer<T>; StateError naming the buffer and both types otherwise.
[[noreturn]] void throwTypeMismatch(const BufferBase& buffer, const std::string& requested);

template <class T>
Buffer<T>& bufferAs(BufferBase& buffer) {
  auto* typed = dynamic_cast<Buffer<T>*>(&buffer);
  if (!typed) {
    throwTypeMismatch(buffer, ValueTypeName<T>::get());
  }
  return *typed;
}

}  // namespace knowteam::worldmodel
