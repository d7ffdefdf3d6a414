#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "knowteam/core/Clock.hpp"

namespace knowteam::servicerobots {

// Calls `step` every `period` on `clock` (thesis §11.2.2: 30 Hz), independent of what agents
// send. On a SystemClock that is real time; on a SimulatedClock the steps run when the clock is
// advanced (deterministic, as fast as the machine goes) or at runAtFactor's pace. A step that
// falls behind is not repeated (Clock::startPeriodic skips catch-up).
class SimulationLoop {
 public:
  SimulationLoop(Clock& clock, Duration period, std::function<void()> step);
  ~SimulationLoop();
  SimulationLoop(const SimulationLoop&) = delete;
  SimulationLoop& operator=(const SimulationLoop&) = delete;

  void start();
  void stop();
  bool running() const { return timer_.active(); }
  std::uint64_t steps() const { return steps_.load(); }

 private:
  Clock& clock_;
  Duration period_;
  std::function<void()> step_;
  std::atomic<std::uint64_t> steps_{0};
  Timer timer_;
};

}  // namespace knowteam::servicerobots
