#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <queue>
#include <vector>

#include "knowteam/core/Time.hpp"

namespace knowteam::detail {

struct TimerEntry {
  std::function<void()> callback;
  Duration period{0};             // zero: one-shot
  std::atomic<bool> done{false};  // cancelled, or a one-shot that has fired
};

// Pending timers ordered by (due, start order), shared by both clocks. Not thread-safe: each
// clock guards it with its own mutex.
class TimerQueue {
 public:
  std::shared_ptr<TimerEntry> add(TimePoint due, std::function<void()> callback, Duration period);

  // Removes cancelled timers from the front and returns the earliest due time, if any.
  std::optional<TimePoint> nextDue();

  // Takes the earliest timer if it is due at or before `upTo`; a periodic one is re-queued at
  // due + period. Returns the entry and its due time.
  struct Due {
    std::shared_ptr<TimerEntry> entry;
    TimePoint due;
  };
  std::optional<Due> popDue(TimePoint upTo);

  bool empty();

 private:
  struct Item {
    TimePoint due;
    std::uint64_t seq;
    std::shared_ptr<TimerEntry> entry;
    bool operator>(const Item& o) const { return due != o.due ? due > o.due : seq > o.seq; }
  };
  void dropCancelled();

  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue_;
  std::uint64_t nextSeq_ = 0;
};

}  // namespace knowteam::detail
