#include "knowteam/servicerobots/SimulationLoop.hpp"

#include "knowteam/core/Error.hpp"

namespace knowteam::servicerobots {

SimulationLoop::SimulationLoop(Clock& clock, Duration period, std::function<void()> step)
    : clock_(clock), period_(period), state_(std::make_shared<State>()) {
  state_->step = std::move(step);
  if (period_ <= Duration::zero())
    throw InputError("the simulation period must be positive");
}

SimulationLoop::~SimulationLoop() {
  stop();
}

void SimulationLoop::start() {
  if (timer_.active())
    return;
  {
    std::lock_guard lock(state_->mutex);
    state_->stopped = false;
  }
  timer_ = clock_.startPeriodic(period_, [state = state_] {
    std::lock_guard lock(state->mutex);
    if (state->stopped)
      return;
    state->step();
    ++state->steps;
  });
}

void SimulationLoop::stop() {
  std::lock_guard lock(state_->mutex);  // waits for a step that is running
  state_->stopped = true;
  timer_.cancel();
}

}  // namespace knowteam::servicerobots
