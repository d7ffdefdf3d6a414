#pragma once

#include <chrono>

namespace knowteam {

// One time type for every library: a monotonic time point with nanosecond resolution. A
// SimulatedClock's time points share the type, so code never knows which clock it runs on.
using Duration = std::chrono::nanoseconds;
using TimePoint = std::chrono::time_point<std::chrono::steady_clock, Duration>;

// Seconds since the clock's epoch, for logs and CSV files.
inline double toSeconds(Duration d) {
  return std::chrono::duration<double>(d).count();
}
inline double toSeconds(TimePoint t) {
  return toSeconds(t.time_since_epoch());
}

inline constexpr Duration fromSeconds(double s) {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}

}  // namespace knowteam
