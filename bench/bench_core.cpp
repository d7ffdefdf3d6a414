// Core building blocks against the standard-library structures one would otherwise use.
//   build/bin/bench_core [OUTDIR]
#include <deque>
#include <map>

#include "BenchTable.hpp"
#include "knowteam/core/RingBuffer.hpp"
#include "knowteam/core/SimulatedClock.hpp"

using namespace knowteam;
using namespace std::chrono_literals;

namespace {

volatile long sink = 0;

// A perception buffer: add one entry, read the newest valid one (a world model's common step).
bench::Case ringBuffer() {
  constexpr std::size_t kOps = 200000;
  bench::Case c{"RingBuffer<int>(64, 1s) add+newestValid", "std::deque<pair> + pop_front", 0, 0};
  c.nsPerOp = bench::measure(
      [&] {
        RingBuffer<int> buffer(64, 1s);
        for (std::size_t i = 0; i < kOps; ++i) {
          const TimePoint t = TimePoint{} + Duration(static_cast<long>(i) * 1000);
          buffer.add(t, static_cast<int>(i));
          if (const auto* e = buffer.newestValid(t)) {
            sink = sink + e->value;
          }
        }
      },
      kOps);
  c.peerNsPerOp = bench::measure(
      [&] {
        std::deque<std::pair<TimePoint, int>> buffer;
        for (std::size_t i = 0; i < kOps; ++i) {
          const TimePoint t = TimePoint{} + Duration(static_cast<long>(i) * 1000);
          buffer.emplace_back(t, static_cast<int>(i));
          if (buffer.size() > 64) {
            buffer.pop_front();
          }
          if (t - buffer.back().first <= 1s) {
            sink = sink + buffer.back().second;
          }
        }
      },
      kOps);
  return c;
}

// Starting and firing one-shot timers on the simulated clock, against a plain ordered multimap
// of callbacks fired in order (what a hand-written simulation loop would do).
bench::Case simulatedTimers() {
  constexpr std::size_t kOps = 20000;
  bench::Case c{"SimulatedClock startTimer+advance", "std::multimap<TimePoint, fn>", 0, 0};
  c.nsPerOp = bench::measure(
      [&] {
        SimulatedClock clock;
        std::vector<Timer> timers;
        timers.reserve(kOps);
        for (std::size_t i = 0; i < kOps; ++i) {
          timers.push_back(clock.startTimer(TimePoint{} + Duration(static_cast<long>(i % 977)),
                                            [] { sink = sink + 1; }));
        }
        clock.advance(1ms);
      },
      kOps);
  c.peerNsPerOp = bench::measure(
      [&] {
        std::multimap<TimePoint, std::function<void()>> timers;
        for (std::size_t i = 0; i < kOps; ++i) {
          timers.emplace(TimePoint{} + Duration(static_cast<long>(i % 977)),
                         [] { sink = sink + 1; });
        }
        for (auto& [t, f] : timers) {
          f();
        }
      },
      kOps);
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  bench::Table table("core");
  table.add(ringBuffer());
  table.add(simulatedTimers());
  table.report(bench::outputDir(argc, argv));
  return 0;
}
