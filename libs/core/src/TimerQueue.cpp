#include "knowteam/core/detail/TimerQueue.hpp"

namespace knowteam::detail {

std::shared_ptr<TimerEntry> TimerQueue::add(TimePoint due, std::function<void()> callback,
                                            Duration period) {
  auto entry = std::make_shared<TimerEntry>();
  entry->callback = std::move(callback);
  entry->period = period;
  queue_.push(Item{due, nextSeq_++, entry});
  return entry;
}

void TimerQueue::dropCancelled() {
  while (!queue_.empty() && queue_.top().entry->done) {
    queue_.pop();
  }
}

std::optional<TimePoint> TimerQueue::nextDue() {
  dropCancelled();
  if (queue_.empty()) {
    return std::nullopt;
  }
  return queue_.top().due;
}

std::optional<TimerQueue::Due> TimerQueue::popDue(TimePoint upTo) {
  dropCancelled();
  if (queue_.empty() || queue_.top().due > upTo) {
    return std::nullopt;
  }
  Item item = queue_.top();
  queue_.pop();
  if (item.entry->period > Duration::zero()) {
    queue_.push(Item{item.due + item.entry->period, nextSeq_++, item.entry});
  } else {
    item.entry->done = true;
  }
  return Due{item.entry, item.due};
}

bool TimerQueue::empty() {
  dropCancelled();
  return queue_.empty();
}

}  // namespace knowteam::detail
