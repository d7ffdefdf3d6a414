#pragma once

#include <memory>

namespace knowteam {

namespace detail {
struct TimerEntry;
}

// Handle of a timer started on a Clock. Move-only; destroying or cancelling it stops the timer.
// A callback that is running while cancel() is called finishes; it is not started again.
class Timer {
 public:
  Timer() = default;
  explicit Timer(std::shared_ptr<detail::TimerEntry> entry) : entry_(std::move(entry)) {}
  Timer(Timer&&) noexcept = default;
  Timer& operator=(Timer&& other) noexcept;
  Timer(const Timer&) = delete;
  Timer& operator=(const Timer&) = delete;
  ~Timer();

  void cancel();
  // Keeps the timer running after the handle is gone (fire-and-forget).
  void detach() { entry_.reset(); }
  bool active() const;

 private:
  std::shared_ptr<detail::TimerEntry> entry_;
};

}  // namespace knowteam
