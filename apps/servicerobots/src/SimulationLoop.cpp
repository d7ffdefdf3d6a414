#include "knowteam/servicerobots/SimulationLoop.hpp"

#include "knowteam/core/Error.hpp"

namespace knowteam::servicerobots {

SimulationLoop::SimulationLoop(Clock& clock, Duration period, std::function<void()> step)
    : clock_(clock), period_(period), step_(std::move(step)) {
  if (period_ <= Duration::zero())
    throw InputError("the simulation period must be positive");
}

SimulationLoop::~SimulationLoop() {
  stop();
}

void SimulationLoop::start() {
  if (timer_.active())
    return;
  timer_ = clock_.startPeriodic(period_, [this] {
    step_();
    ++steps_;
  });
}

void SimulationLoop::stop() {
  timer_.cancel();
}

}  // namespace knowteam::servicerobots
