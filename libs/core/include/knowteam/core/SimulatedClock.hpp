#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>

#include "knowteam/core/Clock.hpp"
#include "knowteam/core/detail/TimerQueue.hpp"

namespace knowteam {

// Time that moves only when told to: by hand (advance/advanceTo), or at a factor of real time
// (runAtFactor), e.g. 10x for an experiment. In manual mode timers fire on the thread that
// advances, in due order, with now() equal to their due time; sleeping threads wake once the
// time has passed their deadline.
class SimulatedClock final : public Clock {
 public:
  explicit SimulatedClock(TimePoint start = TimePoint{});
  ~SimulatedClock() override;
  SimulatedClock(const SimulatedClock&) = delete;
  SimulatedClock& operator=(const SimulatedClock&) = delete;

  TimePoint now() const override;
  bool sleepUntil(TimePoint deadline, std::stop_token stop = {}) override;
  Timer startTimer(TimePoint due, Callback callback) override;
  Timer startPeriodic(Duration period, Callback callback) override;

  // Moves time forward, firing every timer due on the way. Moving backwards is ignored.
  void advance(Duration d);
  void advanceTo(TimePoint t);

  // From now on time flows at `factor` times real time (factor > 0); timers fire on a thread of
  // the clock's own. pause() returns to manual mode, keeping the current time.
  void runAtFactor(double factor);
  void pause();
  double factor() const;

  // Number of threads blocked in sleepUntil. Tests wait for it instead of sleeping.
  std::size_t sleepers() const;
  // Blocks until exactly n threads are sleeping on this clock.
  void waitForSleepers(std::size_t n) const;

 private:
  TimePoint nowLocked() const;
  void fireDueLocked(std::unique_lock<std::mutex>& lock, TimePoint upTo);
  void driverLoop(std::stop_token stop);

  mutable std::mutex mutex_;
  mutable std::condition_variable_any changed_;
  detail::TimerQueue timers_;
  TimePoint base_;                                  // simulated time at realBase_
  std::chrono::steady_clock::time_point realBase_;  // meaningful when factor_ > 0
  double factor_ = 0.0;                             // 0: manual
  std::size_t sleepers_ = 0;
  std::uint64_t generation_ = 0;  // bumped on every change sleepers or the driver must see
  std::jthread driver_;
};

}  // namespace knowteam
