#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>

#include "knowteam/core/Clock.hpp"

namespace knowteam::servicerobots {

// Calls `step` every `period` on `clock` (thesis §11.2.2: 30 Hz), independent of what agents
// send. On a SystemClock that is real time; on a SimulatedClock the steps run when the clock is
// advanced (deterministic, as fast as the machine goes) or at runAtFactor's pace. A step that
// falls behind is not repeated (Clock::startPeriodic skips catch-up). When stop() (or the
// destructor) returns, no step runs any more and none will start; call it from outside `step`.
class SimulationLoop {
 public:
  SimulationLoop(Clock& clock, Duration period, std::function<void()> step);
  ~SimulationLoop();
  SimulationLoop(const SimulationLoop&) = delete;
  SimulationLoop& operator=(const SimulationLoop&) = delete;

  void start();
  void stop();
  bool running() const { return timer_.active(); }
  std::uint64_t steps() const { return state_->steps.load(); }

 private:
  // Shared with the timer's callback, which may still be on the clock's thread when the loop is
  // stopped: it finds `stopped` under the mutex and returns without touching the loop.
  struct State {
    std::mutex mutex;
    bool stopped = true;
    std::function<void()> step;
    std::atomic<std::uint64_t> steps{0};
  };

  Clock& clock_;
  Duration period_;
  std::shared_ptr<State> state_;
  Timer timer_;
};

}  // namespace knowteam::servicerobots
