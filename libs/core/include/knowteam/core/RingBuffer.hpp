#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <vector>

#include "knowteam/core/Time.hpp"

namespace knowteam {

// A bounded history of timestamped values, newest first: the information buffers of a world
// model (a robot's last N perceptions). When full, adding drops the oldest entry. An entry is
// valid while it is younger than the buffer's maximum age. Not thread-safe; the owner guards it.
template <typename T>
class RingBuffer {
 public:
  struct Entry {
    TimePoint time;
    T value;
  };

  // maxAge zero: entries never expire.
  explicit RingBuffer(std::size_t capacity, Duration maxAge = Duration::zero())
      : slots_(capacity), maxAge_(maxAge) {
    if (capacity == 0) {
      throw std::invalid_argument("RingBuffer: capacity must be at least 1");
    }
  }

  void add(TimePoint time, T value) {
    head_ = (head_ + 1) % slots_.size();
    slots_[head_] = Entry{time, std::move(value)};
    if (size_ < slots_.size()) {
      ++size_;
    }
  }

  std::size_t capacity() const { return slots_.size(); }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  Duration maxAge() const { return maxAge_; }
  void clear() {
    for (auto& s : slots_) {
      s.reset();
    }
    size_ = 0;
  }

  // i = 0 is the newest entry. Throws std::out_of_range past the oldest one.
  const Entry& at(std::size_t i) const {
    if (i >= size_) {
      throw std::out_of_range("RingBuffer::at: index " + std::to_string(i) + " >= size " +
                              std::to_string(size_));
    }
    return *slots_[(head_ + slots_.size() - i) % slots_.size()];
  }

  bool isValid(const Entry& e, TimePoint now) const {
    return maxAge_ == Duration::zero() || now - e.time <= maxAge_;
  }

  // The newest entry if it is still valid at `now`.
  const Entry* newestValid(TimePoint now) const {
    return (size_ > 0 && isValid(at(0), now)) ? &at(0) : nullptr;
  }

  // Valid entries, newest first.
  std::vector<Entry> valid(TimePoint now) const {
    std::vector<Entry> out;
    for (std::size_t i = 0; i < size_ && isValid(at(i), now); ++i) {
      out.push_back(at(i));
    }
    return out;
  }

  // The newest entry taken at or before `time` (and still valid at `now`).
  const Entry* atOrBefore(TimePoint time, TimePoint now) const {
    for (std::size_t i = 0; i < size_; ++i) {
      const Entry& e = at(i);
      if (!isValid(e, now)) {
        return nullptr;
      }
      if (e.time <= time) {
        return &e;
      }
    }
    return nullptr;
  }

 private:
  std::vector<std::optional<Entry>> slots_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  Duration maxAge_;
};

}  // namespace knowteam
