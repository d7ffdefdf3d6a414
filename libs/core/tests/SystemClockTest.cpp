#include <gtest/gtest.h>

#include <future>
#include <thread>

#include "knowteam/core/SystemClock.hpp"

using namespace knowteam;
using namespace std::chrono_literals;

TEST(SystemClock, IsMonotonic) {
  SystemClock clock;
  const auto a = clock.now();
  const auto b = clock.now();
  EXPECT_LE(a, b);
}

TEST(SystemClock, SleepsAtLeastTheDuration) {
  SystemClock clock;
  const auto start = clock.now();
  EXPECT_TRUE(clock.sleepFor(2ms));
  EXPECT_GE(clock.now() - start, 2ms);
}

TEST(SystemClock, TimerFiresNotBeforeItsDueTime) {
  SystemClock clock;
  std::promise<TimePoint> fired;
  const auto due = clock.now() + 1ms;
  Timer t = clock.startTimer(due, [&] { fired.set_value(clock.now()); });
  EXPECT_GE(fired.get_future().get(), due);
}

TEST(SystemClock, PeriodicTimerRepeats) {
  SystemClock clock;
  std::promise<void> third;
  int count = 0;  // only the clock's timer thread touches it
  Timer t = clock.startPeriodic(1ms, [&] {
    if (++count == 3) {
      third.set_value();
    }
  });
  third.get_future().wait();
  t.cancel();
  EXPECT_FALSE(t.active());
}

TEST(SystemClock, StopRequestEndsASleepEarly) {
  SystemClock clock;
  std::promise<bool> result;
  std::jthread sleeper([&](std::stop_token stop) { result.set_value(clock.sleepFor(1h, stop)); });
  sleeper.request_stop();
  EXPECT_FALSE(result.get_future().get());
}
