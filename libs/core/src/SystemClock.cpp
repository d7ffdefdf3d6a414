#include "knowteam/core/SystemClock.hpp"

#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "knowteam/core/detail/TimerQueue.hpp"

namespace knowteam {

struct SystemClock::Impl {
  std::mutex mutex;
  std::condition_variable_any wakeup;
  detail::TimerQueue timers;
  std::uint64_t generation = 0;
  std::jthread worker;  // started with the first timer

  void ensureWorker() {
    if (!worker.joinable()) {
      worker = std::jthread([this](std::stop_token stop) { run(stop); });
    }
  }

  void run(std::stop_token stop) {
    std::unique_lock lock(mutex);
    while (!stop.stop_requested()) {
      while (auto due = timers.popDue(std::chrono::steady_clock::now())) {
        lock.unlock();
        if (!(due->entry->period > Duration::zero() && due->entry->done)) {
          due->entry->callback();
        }
        lock.lock();
      }
      const auto seen = generation;
      const auto changed = [&] { return generation != seen; };
      if (auto next = timers.nextDue()) {
        wakeup.wait_until(lock, stop, *next, changed);
      } else {
        wakeup.wait(lock, stop, changed);
      }
    }
  }

  Timer add(TimePoint due, std::function<void()> callback, Duration period) {
    std::lock_guard lock(mutex);
    auto entry = timers.add(due, std::move(callback), period);
    ++generation;
    wakeup.notify_all();
    ensureWorker();
    return Timer(std::move(entry));
  }
};

SystemClock::SystemClock() : impl_(std::make_unique<Impl>()) {}

SystemClock::~SystemClock() {
  if (impl_->worker.joinable()) {
    impl_->worker.request_stop();
    impl_->worker.join();
  }
}

TimePoint SystemClock::now() const {
  return std::chrono::steady_clock::now();
}

bool SystemClock::sleepUntil(TimePoint deadline, std::stop_token stop) {
  std::mutex m;
  std::condition_variable_any cv;
  std::unique_lock lock(m);
  while (std::chrono::steady_clock::now() < deadline) {
    if (stop.stop_requested()) {
      return false;
    }
    cv.wait_until(lock, stop, deadline, [] { return false; });
  }
  return true;
}

Timer SystemClock::startTimer(TimePoint due, Callback callback) {
  return impl_->add(due, std::move(callback), Duration::zero());
}

Timer SystemClock::startPeriodic(Duration period, Callback callback) {
  if (period <= Duration::zero()) {
    throw std::invalid_argument("SystemClock::startPeriodic: period must be positive");
  }
  return impl_->add(now() + period, std::move(callback), period);
}

}  // namespace knowteam
