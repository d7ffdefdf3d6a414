// The knowledge base's worker thread: results, exceptions and calls from many threads, with and
// without spinning for the hand-off (spin 0 always takes the blocking path).
#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "Worker.hpp"

using knowteam::kb::Worker;

namespace {

class WorkerSpin : public ::testing::TestWithParam<std::chrono::nanoseconds> {};

}  // namespace

TEST_P(WorkerSpin, ReturnsResultsAndRethrows) {
  Worker worker(GetParam());
  EXPECT_EQ(worker.run([] { return 42; }), 42);
  EXPECT_EQ(worker.run([] { return std::string("clingo"); }), "clingo");
  int touched = 0;
  worker.run([&] { touched = 1; });
  EXPECT_EQ(touched, 1);
  EXPECT_THROW(worker.run([]() -> int { throw std::runtime_error("refused"); }),
               std::runtime_error);
  EXPECT_FALSE(worker.onWorkerThread());
  EXPECT_TRUE(worker.run([&] { return worker.onWorkerThread(); }));
  // A task that calls run() again runs at once.
  EXPECT_EQ(worker.run([&] { return worker.run([] { return 7; }) + 1; }), 8);
}

// A call that outlasts any spin: it waits for another thread, which the caller cannot know.
TEST_P(WorkerSpin, WaitsForLongCalls) {
  Worker worker(GetParam());
  for (int round = 0; round < 20; ++round) {
    std::promise<int> value;
    std::atomic<bool> started{false};
    std::thread helper([&] {
      while (!started.load()) {
        std::this_thread::yield();
      }
      value.set_value(round);
    });
    EXPECT_EQ(worker.run([&] {
      started = true;
      return value.get_future().get();
    }),
              round);
    helper.join();
  }
}

TEST_P(WorkerSpin, SerialisesCallsFromManyThreads) {
  Worker worker(GetParam());
  constexpr int kThreads = 8;
  constexpr int kCalls = 500;
  long counter = 0;  // touched on the worker thread only
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < kCalls; ++i) {
        worker.run([&] { ++counter; });
      }
    });
  }
  for (auto& thread : threads) {
    thread.join();
  }
  EXPECT_EQ(worker.run([&] { return counter; }), long{kThreads} * kCalls);
}

INSTANTIATE_TEST_SUITE_P(Spins, WorkerSpin,
                         ::testing::Values(std::chrono::nanoseconds(0), Worker::kSpin,
                                           std::chrono::nanoseconds(std::chrono::seconds(1))));
