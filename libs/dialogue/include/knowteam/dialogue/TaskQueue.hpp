#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/core/RecordFile.hpp"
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
//
// With a file (docs/formats/task-log.md) what is acknowledged survives a crash: a task is
// written (and synced) before push() returns, so before the Command's reply leaves; it stays
// until taken() says it was handed on, so a crash in between hands it on again after the restart,
// with the same number. The same Command (sender, act id) is queued once, however often it comes.
class TaskQueue {
 public:
  TaskQueue() = default;
  explicit TaskQueue(std::filesystem::path file, bool sync = true);

  // The task's number: a new one, or the one the same Command got before.
  std::uint64_t push(AgentId from, std::uint64_t actId, Task task, TimePoint received);
  // The oldest task not taken yet, left in the queue.
  std::optional<QueuedTask> next() const;
  // The task was handed on: it leaves the queue (a no-op for a number not in it).
  void taken(std::uint64_t number);
  // next() and taken() in one, for consumers that cannot lose a task on the way.
  std::optional<QueuedTask> tryPop();
  std::size_t size() const;
  // No task waits: one atomic load, no lock (an agent asks this every cycle).
  bool empty() const { return waiting_.load(std::memory_order_acquire) == 0; }
  // What was wrong with the file when it was opened (docs/formats/record-file.md), if anything.
  const std::optional<std::string>& damage() const { return damage_; }

 private:
  using Key = std::pair<AgentId, std::uint64_t>;  // sender, act id
  // Numbers of taken tasks remembered, so a Command resent after its task was taken is not
  // queued again (older ones have long left the freshness window).
  static constexpr std::size_t kRememberedTaken = 4096;

  void load(const std::filesystem::path& file, const RecordFileContents& contents);
  void compactLocked();
  void rememberTaken(const Key& key, std::uint64_t number);

  mutable std::mutex mutex_;
  std::deque<QueuedTask> tasks_;
  std::atomic<std::size_t> waiting_{0};   // tasks_.size(), set under mutex_ after each change
  std::map<Key, std::uint64_t> numbers_;  // every Command queued or remembered taken
  std::deque<Key> takenOrder_;
  std::uint64_t next_ = 1;
  std::optional<RecordFile> file_;
  std::optional<std::string> damage_;
};

}  // namespace knowteam::dialogue
