#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <thread>
#include <vector>

#include "knowteam/core/SimulatedClock.hpp"

using namespace knowteam;
using namespace std::chrono_literals;

namespace {
TimePoint at(Duration d) {
  return TimePoint{} + d;
}
}  // namespace

TEST(SimulatedClock, StartsWhereToldAndMovesOnlyWhenAdvanced) {
  SimulatedClock clock(at(5s));
  EXPECT_EQ(clock.now(), at(5s));
  EXPECT_EQ(clock.now(), at(5s));
  clock.advance(250ms);
  EXPECT_EQ(clock.now(), at(5250ms));
  clock.advanceTo(at(1s));  // backwards is ignored
  EXPECT_EQ(clock.now(), at(5250ms));
}

TEST(SimulatedClock, TimersFireInTimeOrderWithNowAtTheirDueTime) {
  SimulatedClock clock;
  std::vector<std::pair<int, TimePoint>> fired;
  auto record = [&](int id) { return [&, id] { fired.emplace_back(id, clock.now()); }; };
  Timer t3 = clock.startTimer(at(30ms), record(3));
  Timer t1 = clock.startTimer(at(10ms), record(1));
  Timer t2a = clock.startTimer(at(20ms), record(20));
  Timer t2b = clock.startTimer(at(20ms), record(21));

  clock.advance(15ms);
  ASSERT_EQ(fired.size(), 1u);
  clock.advance(100ms);
  ASSERT_EQ(fired.size(), 4u);
  EXPECT_EQ(fired[0], std::make_pair(1, at(10ms)));
  EXPECT_EQ(fired[1], std::make_pair(20, at(20ms)));
  EXPECT_EQ(fired[2], std::make_pair(21, at(20ms)));
  EXPECT_EQ(fired[3], std::make_pair(3, at(30ms)));
  EXPECT_EQ(clock.now(), at(115ms));
  EXPECT_FALSE(t1.active());
}

TEST(SimulatedClock, CancelledAndDestroyedTimersDoNotFireDetachedOnesDo) {
  SimulatedClock clock;
  int cancelled = 0, destroyed = 0, detached = 0;
  Timer a = clock.startTimer(at(1s), [&] { ++cancelled; });
  a.cancel();
  {
    Timer b = clock.startTimer(at(1s), [&] { ++destroyed; });
  }
  clock.startTimer(at(1s), [&] { ++detached; }).detach();
  clock.advance(2s);
  EXPECT_EQ(cancelled, 0);
  EXPECT_EQ(destroyed, 0);
  EXPECT_EQ(detached, 1);
}

TEST(SimulatedClock, PeriodicTimerFiresEveryPeriodUntilCancelled) {
  SimulatedClock clock;
  std::vector<TimePoint> times;
  Timer t = clock.startPeriodic(10ms, [&] { times.push_back(clock.now()); });
  clock.advance(35ms);
  EXPECT_EQ(times, (std::vector<TimePoint>{at(10ms), at(20ms), at(30ms)}));
  t.cancel();
  clock.advance(100ms);
  EXPECT_EQ(times.size(), 3u);
}

TEST(SimulatedClock, TimerStartedInsideACallbackFiresInTheSameAdvanceWhenDue) {
  SimulatedClock clock;
  std::vector<int> order;
  Timer inner;
  Timer outer = clock.startTimer(at(10ms), [&] {
    order.push_back(1);
    inner = clock.startTimer(clock.now() + 5ms, [&] { order.push_back(2); });
  });
  clock.advance(20ms);
  EXPECT_EQ(order, (std::vector<int>{1, 2}));
}

TEST(SimulatedClock, SleepingThreadsWakeWhenTimePassesTheirDeadlines) {
  SimulatedClock clock;
  constexpr int kThreads = 3;
  std::atomic<bool> woke[kThreads] = {false, false, false};
  TimePoint seen[kThreads];
  std::vector<std::jthread> threads;
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([&, i] {
      EXPECT_TRUE(clock.sleepUntil(at((i + 1) * 100ms)));
      seen[i] = clock.now();
      woke[i] = true;
    });
  }
  clock.waitForSleepers(3);

  clock.advanceTo(at(150ms));
  clock.waitForSleepers(2);  // the two later ones are still inside sleepUntil
  threads[0].join();
  EXPECT_TRUE(woke[0]);
  EXPECT_FALSE(woke[1]);
  EXPECT_FALSE(woke[2]);

  clock.advanceTo(at(300ms));
  clock.waitForSleepers(0);
  threads[1].join();
  threads[2].join();
  for (int i = 0; i < kThreads; ++i) {
    EXPECT_TRUE(woke[i]);
    EXPECT_GE(seen[i], at((i + 1) * 100ms));
  }
}

TEST(SimulatedClock, StopRequestEndsASleepEarly) {
  SimulatedClock clock;
  std::promise<bool> result;
  std::jthread sleeper(
      [&](std::stop_token stop) { result.set_value(clock.sleepUntil(at(1000s), stop)); });
  clock.waitForSleepers(1);
  sleeper.request_stop();
  EXPECT_FALSE(result.get_future().get());
  EXPECT_EQ(clock.now(), TimePoint{});
}

TEST(SimulatedClock, SleepUntilThePastReturnsAtOnce) {
  SimulatedClock clock(at(10s));
  EXPECT_TRUE(clock.sleepUntil(at(1s)));
  EXPECT_EQ(clock.sleepers(), 0u);
}

TEST(SimulatedClock, RunsAtAFactorOfRealTime) {
  SimulatedClock clock(at(100s));
  clock.runAtFactor(1000.0);
  EXPECT_EQ(clock.factor(), 1000.0);

  const auto realStart = std::chrono::steady_clock::now();
  const auto simStart = clock.now();
  EXPECT_TRUE(clock.sleepFor(2s));  // 2 s simulated: about 2 ms real
  EXPECT_GE(clock.now() - simStart, 2s);
  // Simulated time can only run ahead of real time by the factor, never behind it.
  EXPECT_GE(std::chrono::steady_clock::now() - realStart, 2ms);

  std::promise<TimePoint> fired;
  const TimePoint due = clock.now() + 1s;
  Timer t = clock.startTimer(due, [&] { fired.set_value(clock.now()); });
  EXPECT_GE(fired.get_future().get(), due);

  clock.pause();
  EXPECT_EQ(clock.factor(), 0.0);
  const TimePoint frozen = clock.now();
  EXPECT_EQ(clock.now(), frozen);
  clock.advance(1s);
  EXPECT_EQ(clock.now(), frozen + 1s);
}

TEST(SimulatedClock, RejectsNonPositiveFactorsAndPeriods) {
  SimulatedClock clock;
  EXPECT_THROW(clock.runAtFactor(0.0), std::invalid_argument);
  EXPECT_THROW(clock.runAtFactor(-2.0), std::invalid_argument);
  EXPECT_THROW((void)clock.startPeriodic(Duration::zero(), [] {}), std::invalid_argument);
}
