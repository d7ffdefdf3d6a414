#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>
#include <vector>

#include "knowteam/core/Clock.hpp"

namespace knowteam::engine {

// A fixed set of worker threads that run behaviours at their due times (BehaviourThreading::Pool):
// many behaviours, few threads. One dispatcher sleeps on the clock until the earliest due job and
// hands it to a worker; a job returns its next due time, or nothing when it is done.
class BehaviourPool {
 public:
  using Job = std::function<std::optional<TimePoint>()>;

  BehaviourPool(Clock& clock, std::size_t threads);
  ~BehaviourPool();
  BehaviourPool(const BehaviourPool&) = delete;
  BehaviourPool& operator=(const BehaviourPool&) = delete;

  std::uint64_t add(TimePoint due, Job job);
  // When it returns, the job is not running and never runs again.
  void remove(std::uint64_t id);

 private:
  struct Entry {
    TimePoint due;
    Job job;
    bool queued = false;
    bool running = false;
  };

  void dispatch(std::stop_token stop);
  void work(std::stop_token stop);
  // Wakes the dispatcher if it sleeps past `due`. Caller holds the mutex.
  void wakeFor(TimePoint due);

  Clock& clock_;
  std::mutex mutex_;
  std::condition_variable_any changed_;
  std::map<std::uint64_t, Entry> jobs_;
  std::deque<std::uint64_t> ready_;
  std::uint64_t nextId_ = 1;
  bool dirty_ = false;
  std::optional<std::stop_source> sleep_;
  TimePoint sleepingUntil_{};
  std::vector<std::jthread> workers_;
  std::jthread dispatcher_;
};

}  // namespace knowteam::engine
