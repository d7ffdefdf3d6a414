#pragma once

#include <memory>

#include "knowteam/core/Clock.hpp"

namespace knowteam {

namespace detail {
class TimerQueue;
}

// Real monotonic time (std::chrono::steady_clock). Timers run on one thread of the clock's own,
// started with the first timer.
class SystemClock final : public Clock {
 public:
  SystemClock();
  ~SystemClock() override;
  SystemClock(const SystemClock&) = delete;
  SystemClock& operator=(const SystemClock&) = delete;

  TimePoint now() const override;
  bool sleepUntil(TimePoint deadline, std::stop_token stop = {}) override;
  Timer startTimer(TimePoint due, Callback callback) override;
  Timer startPeriodic(Duration period, Callback callback) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace knowteam
