#pragma once

#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/core/Time.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"

namespace knowteam::dialogue {

struct QueuedTask {
  std::uint64_t number = 0;  // 1, 2, 3, ... in arrival order
  AgentId from;
  std::uint64_t actId = 0;  // the Command it came with
  Task task;
  TimePoint received;
};

// Commands waiting for the agent's operator (thesis Figure 9.2). Thread-safe.
class TaskQueue {
 public:
  std::uint64_t push(AgentId from, std::uint64_t actId, Task task, TimePoint received);
  std::optional<QueuedTask> tryPop();
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::deque<QueuedTask> tasks_;
  std::uint64_t next_ = 1;
};

}  // namespace knowteam::dialogue
