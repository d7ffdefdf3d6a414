#include "knowteam/dialogue/TaskQueue.hpp"

namespace knowteam::dialogue {

std::uint64_t TaskQueue::push(AgentId from, std::uint64_t actId, Task task, TimePoint received) {
  std::lock_guard lock(mutex_);
  const std::uint64_t number = next_++;
  tasks_.push_back(QueuedTask{number, from, actId, std::move(task), received});
  return number;
}

std::optional<QueuedTask> TaskQueue::tryPop() {
  std::lock_guard lock(mutex_);
  if (tasks_.empty()) {
    return std::nullopt;
  }
  QueuedTask t = std::move(tasks_.front());
  tasks_.pop_front();
  return t;
}

std::size_t TaskQueue::size() const {
  std::lock_guard lock(mutex_);
  return tasks_.size();
}

}  // namespace knowteam::dialogue
