#include "knowteam/core/SimulatedClock.hpp"

#include <algorithm>
#include <stdexcept>

namespace knowteam {

namespace {
using RealClock = std::chrono::steady_clock;
}

SimulatedClock::SimulatedClock(TimePoint start) : base_(start) {}

SimulatedClock::~SimulatedClock() {
  pause();
}

TimePoint SimulatedClock::nowLocked() const {
  if (factor_ <= 0.0) {
    return base_;
  }
  const auto real = std::chrono::duration<double, std::nano>(RealClock::now() - realBase_);
  return base_ + std::chrono::duration_cast<Duration>(real * factor_);
}

TimePoint SimulatedClock::now() const {
  std::lock_guard lock(mutex_);
  return nowLocked();
}

bool SimulatedClock::sleepUntil(TimePoint deadline, std::stop_token stop) {
  std::unique_lock lock(mutex_);
  ++sleepers_;
  changed_.notify_all();
  bool reached = false;
  for (;;) {
    if (nowLocked() >= deadline) {
      reached = true;
      break;
    }
    if (stop.stop_requested()) {
      break;
    }
    const auto generation = generation_;
    const auto changed = [&] { return generation_ != generation; };
    if (factor_ > 0.0) {
      const auto simLeft = std::chrono::duration<double, std::nano>(deadline - base_) / factor_;
      const auto realDeadline =
          realBase_ + std::chrono::duration_cast<RealClock::duration>(simLeft);
      changed_.wait_until(lock, stop, realDeadline, changed);
    } else {
      changed_.wait(lock, stop, changed);
    }
  }
  --sleepers_;
  changed_.notify_all();
  return reached;
}

Timer SimulatedClock::startTimer(TimePoint due, Callback callback) {
  std::lock_guard lock(mutex_);
  auto entry = timers_.add(due, std::move(callback), Duration::zero());
  ++generation_;
  changed_.notify_all();
  return Timer(std::move(entry));
}

Timer SimulatedClock::startPeriodic(Duration period, Callback callback) {
  if (period <= Duration::zero()) {
    throw std::invalid_argument("SimulatedClock::startPeriodic: period must be positive");
  }
  std::lock_guard lock(mutex_);
  auto entry = timers_.add(nowLocked() + period, std::move(callback), period);
  ++generation_;
  changed_.notify_all();
  return Timer(std::move(entry));
}

void SimulatedClock::fireDueLocked(std::unique_lock<std::mutex>& lock, TimePoint upTo) {
  while (auto due = timers_.popDue(upTo)) {
    if (factor_ <= 0.0) {
      base_ = std::max(base_, due->due);
    }
    ++generation_;
    changed_.notify_all();
    lock.unlock();
    // A periodic timer cancelled by an earlier callback in this round is not called.
    if (!(due->entry->period > Duration::zero() && due->entry->done)) {
      due->entry->callback();
    }
    lock.lock();
  }
}

void SimulatedClock::advance(Duration d) {
  TimePoint target;
  {
    std::lock_guard lock(mutex_);
    target = nowLocked() + d;
  }
  advanceTo(target);
}

void SimulatedClock::advanceTo(TimePoint t) {
  std::unique_lock lock(mutex_);
  if (factor_ > 0.0) {
    // Running: a jump moves the origin of the real-time mapping; the driver fires the timers.
    if (t > nowLocked()) {
      base_ = t;
      realBase_ = RealClock::now();
    }
  } else {
    if (t <= base_) {
      return;
    }
    fireDueLocked(lock, t);
    base_ = std::max(base_, t);
  }
  ++generation_;
  changed_.notify_all();
}

void SimulatedClock::runAtFactor(double factor) {
  if (!(factor > 0.0)) {
    throw std::invalid_argument("SimulatedClock::runAtFactor: factor must be positive");
  }
  std::unique_lock lock(mutex_);
  base_ = nowLocked();
  realBase_ = RealClock::now();
  const bool wasRunning = factor_ > 0.0;
  factor_ = factor;
  ++generation_;
  changed_.notify_all();
  lock.unlock();
  if (!wasRunning) {
    driver_ = std::jthread([this](std::stop_token stop) { driverLoop(stop); });
  }
}

void SimulatedClock::pause() {
  {
    std::lock_guard lock(mutex_);
    base_ = nowLocked();
    factor_ = 0.0;
    ++generation_;
    changed_.notify_all();
  }
  if (driver_.joinable()) {
    driver_.request_stop();
    driver_.join();
  }
}

double SimulatedClock::factor() const {
  std::lock_guard lock(mutex_);
  return factor_;
}

void SimulatedClock::driverLoop(std::stop_token stop) {
  std::unique_lock lock(mutex_);
  while (!stop.stop_requested() && factor_ > 0.0) {
    fireDueLocked(lock, nowLocked());
    if (stop.stop_requested() || factor_ <= 0.0) {
      break;
    }
    const auto generation = generation_;
    const auto changed = [&] { return generation_ != generation; };
    if (auto next = timers_.nextDue()) {
      const auto simLeft = std::chrono::duration<double, std::nano>(*next - base_) / factor_;
      const auto realDeadline =
          realBase_ + std::chrono::duration_cast<RealClock::duration>(simLeft);
      changed_.wait_until(lock, stop, realDeadline, changed);
    } else {
      changed_.wait(lock, stop, changed);
    }
  }
}

std::size_t SimulatedClock::sleepers() const {
  std::lock_guard lock(mutex_);
  return sleepers_;
}

void SimulatedClock::waitForSleepers(std::size_t n) const {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return sleepers_ == n; });
}

}  // namespace knowteam
