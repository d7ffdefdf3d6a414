#include "knowteam/core/Timer.hpp"

#include "knowteam/core/detail/TimerQueue.hpp"

namespace knowteam {

Timer& Timer::operator=(Timer&& other) noexcept {
  if (this != &other) {
    cancel();
    entry_ = std::move(other.entry_);
  }
  return *this;
}

Timer::~Timer() {
  cancel();
}

void Timer::cancel() {
  if (entry_) {
    entry_->done = true;
    entry_.reset();
  }
}

bool Timer::active() const {
  return entry_ && !entry_->done;
}

}  // namespace knowteam
