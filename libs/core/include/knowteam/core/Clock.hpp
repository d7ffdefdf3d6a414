#pragma once

#include <functional>
#include <stop_token>

#include "knowteam/core/Time.hpp"
#include "knowteam/core/Timer.hpp"

namespace knowteam {

// The source of time for everything that waits. Every timeout in every library goes through a
// Clock, so that an experiment can run faster than real time and tests are deterministic.
class Clock {
 public:
  using Callback = std::function<void()>;

  virtual ~Clock() = default;

  virtual TimePoint now() const = 0;

  // Blocks the calling thread until now() >= deadline or stop is requested.
  // Returns true when the deadline was reached, false when stopped early.
  virtual bool sleepUntil(TimePoint deadline, std::stop_token stop = {}) = 0;
  bool sleepFor(Duration d, std::stop_token stop = {}) { return sleepUntil(now() + d, stop); }

  // Calls callback once at `due`. Timers due at the same time fire in the order they were started.
  [[nodiscard]] virtual Timer startTimer(TimePoint due, Callback callback) = 0;
  // Calls callback every `period`, the first time at now() + period. Catch-up is skipped: a
  // periodic timer that falls behind fires once and is rescheduled from its last due time.
  [[nodiscard]] virtual Timer startPeriodic(Duration period, Callback callback) = 0;
};

}  // namespace knowteam
