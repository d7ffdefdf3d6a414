#include "BehaviourPool.hpp"

#include <algorithm>

namespace knowteam::engine {

BehaviourPool::BehaviourPool(Clock& clock, std::size_t threads) : clock_(clock) {
  for (std::size_t i = 0; i < std::max<std::size_t>(1, threads); ++i) {
    workers_.emplace_back([this](std::stop_token stop) { work(stop); });
  }
  dispatcher_ = std::jthread([this](std::stop_token stop) { dispatch(stop); });
}

BehaviourPool::~BehaviourPool() {
  dispatcher_.request_stop();
  for (auto& w : workers_) {
    w.request_stop();
  }
  {
    std::lock_guard lock(mutex_);
    if (sleep_) {
      sleep_->request_stop();
    }
  }
  changed_.notify_all();
  dispatcher_ = {};
  workers_.clear();  // joins
}

void BehaviourPool::wakeFor(TimePoint due) {
  if (sleep_ && due < sleepingUntil_) {
    sleep_->request_stop();
  }
  dirty_ = true;
  changed_.notify_all();
}

std::uint64_t BehaviourPool::add(TimePoint due, Job job) {
  std::lock_guard lock(mutex_);
  const auto id = nextId_++;
  jobs_.emplace(id, Entry{due, std::move(job)});
  wakeFor(due);
  return id;
}

void BehaviourPool::remove(std::uint64_t id) {
  std::unique_lock lock(mutex_);
  // A running job finishes its call first; a queued one is taken out of the queue.
  changed_.wait(lock, [&] {
    const auto it = jobs_.find(id);
    return it == jobs_.end() || !it->second.running;
  });
  jobs_.erase(id);
  std::erase(ready_, id);
  dirty_ = true;
  changed_.notify_all();
}

void BehaviourPool::dispatch(std::stop_token stop) {
  std::unique_lock lock(mutex_);
  while (!stop.stop_requested()) {
    const Entry* earliest = nullptr;
    std::uint64_t earliestId = 0;
    for (auto& [id, e] : jobs_) {
      if (!e.queued && !e.running && (earliest == nullptr || e.due < earliest->due)) {
        earliest = &e;
        earliestId = id;
      }
    }
    if (earliest == nullptr) {
      changed_.wait(lock, stop, [this] { return dirty_; });
      dirty_ = false;
      continue;
    }
    if (earliest->due <= clock_.now()) {
      jobs_[earliestId].queued = true;
      ready_.push_back(earliestId);
      changed_.notify_all();
      continue;
    }
    std::stop_source wake;
    sleep_ = wake;
    sleepingUntil_ = earliest->due;
    dirty_ = false;
    lock.unlock();
    {
      std::stop_callback forward(stop, [&wake] { wake.request_stop(); });
      clock_.sleepUntil(sleepingUntil_, wake.get_token());
    }
    lock.lock();
    sleep_.reset();
  }
}

void BehaviourPool::work(std::stop_token stop) {
  std::unique_lock lock(mutex_);
  while (!stop.stop_requested()) {
    if (!changed_.wait(lock, stop, [this] { return !ready_.empty(); })) {
      return;
    }
    const auto id = ready_.front();
    ready_.pop_front();
    auto it = jobs_.find(id);
    if (it == jobs_.end()) {
      continue;
    }
    it->second.queued = false;
    it->second.running = true;
    Job job = it->second.job;
    lock.unlock();
    const auto next = job();
    lock.lock();
    it = jobs_.find(id);
    if (it == jobs_.end()) {
      continue;
    }
    it->second.running = false;
    if (next) {
      it->second.due = *next;
      wakeFor(*next);
    } else {
      jobs_.erase(it);
      dirty_ = true;
      changed_.notify_all();
    }
  }
}

}  // namespace knowteam::engine
