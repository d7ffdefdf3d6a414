// Information buffers: capacity, validity by age on a simulated clock, versions, value types, and
// writes from another thread while the graph steps.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "knowteam/core/Error.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/worldmodel/WorldModel.hpp"

using namespace knowteam;
using namespace knowteam::worldmodel;
using namespace std::chrono_literals;

namespace {

struct Sighting {
  std::string cup;
  int x = 0;
};

class CountingNode final : public Node {
 public:
  explicit CountingNode(std::string input) : input_(std::move(input)) {}
  void run(NodeContext& context) override {
    seen += context.input<int>(input_).validEntries().size();
    ++runs;
  }
  std::size_t runs = 0;
  std::size_t seen = 0;

 private:
  std::string input_;
};

}  // namespace

TEST(Buffer, KeepsTheNewestCapacityValuesNewestFirst) {
  SimulatedClock clock;
  WorldModel model(clock, {});
  auto& buffer = model.addBuffer<int>("numbers", 3, 0s);
  for (int i = 1; i <= 5; ++i) {
    buffer.add(i);
    clock.advance(1s);
  }
  EXPECT_EQ(buffer.capacity(), 3u);
  EXPECT_EQ(buffer.size(), 3u);
  const auto entries = buffer.entries();
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].value, 5);
  EXPECT_EQ(entries[2].value, 3);
  EXPECT_EQ(entries[0].time, TimePoint{} + 4s);  // stamped by the clock
  EXPECT_EQ(buffer.version(), 5u);
}

TEST(Buffer, EntriesExpireByAgeOnTheClock) {
  SimulatedClock clock;
  WorldModel model(clock, {});
  auto& buffer = model.addBuffer<Sighting>("sightings", 8, 2s);
  buffer.add({"c1", 1});
  clock.advance(1s);
  buffer.add({"c2", 2});
  EXPECT_EQ(buffer.validEntries().size(), 2u);

  clock.advance(1s);  // c1 is exactly 2 s old: still valid
  EXPECT_EQ(buffer.validEntries().size(), 2u);
  clock.advance(1ns);
  const auto valid = buffer.validEntries();
  ASSERT_EQ(valid.size(), 1u);
  EXPECT_EQ(valid[0].value.cup, "c2");
  ASSERT_TRUE(buffer.newestValid());
  EXPECT_EQ(buffer.newestValid()->value.cup, "c2");

  clock.advance(1s);
  EXPECT_FALSE(buffer.newestValid());
  EXPECT_TRUE(buffer.newest());  // still there, no longer valid
  EXPECT_EQ(buffer.newest()->value.cup, "c2");
}

TEST(Buffer, AddWithATimeStampsThatTime) {
  SimulatedClock clock(TimePoint{} + 10s);
  WorldModel model(clock, {});
  auto& buffer = model.addBuffer<int>("numbers", 4, 5s);
  buffer.add(TimePoint{} + 4s, 1);  // taken 6 s ago: expired on arrival
  buffer.add(TimePoint{} + 8s, 2);
  ASSERT_EQ(buffer.validEntries().size(), 1u);
  EXPECT_EQ(buffer.validEntries()[0].value, 2);
}

TEST(Buffer, ABufferOfAnotherTypeIsAnErrorNamingBothTypes) {
  SimulatedClock clock;
  WorldModel model(clock, {});
  model.addBuffer<nlohmann::json>("sightings", 4, 1s);
  try {
    model.buffer<int>("sightings");
    FAIL() << "expected a StateError";
  } catch (const StateError& e) {
    EXPECT_NE(std::string(e.what()).find("'sightings'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("int"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(model.buffer<nlohmann::json>("sightings"));
}

TEST(Buffer, AnUnknownBufferIsAnErrorListingTheKnownOnes) {
  SimulatedClock clock;
  WorldModel model(clock, {});
  model.addBuffer<int>("pose", 1, 0s);
  try {
    model.buffer<int>("poses");
    FAIL() << "expected a StateError";
  } catch (const StateError& e) {
    EXPECT_NE(std::string(e.what()).find("no buffer named 'poses' (buffers: pose)"),
              std::string::npos)
        << e.what();
  }
}

TEST(Buffer, ZeroCapacityNegativeAgeAndTakenNamesAreRefused) {
  SimulatedClock clock;
  WorldModel model(clock, {});
  EXPECT_THROW(model.addBuffer<int>("a", 0, 1s), InputError);
  EXPECT_THROW(model.addBuffer<int>("a", 1, -1s), InputError);
  model.addBuffer<int>("a", 1, 1s);
  EXPECT_THROW(model.addBuffer<double>("a", 1, 1s), InputError);
}

TEST(Buffer, WritesFromAnotherThreadWhileSteppingLoseNothing) {
  SimulatedClock clock;
  WorldModel model(clock, {});
  auto& buffer = model.addBuffer<int>("numbers", 16, 0s);
  auto counter = std::make_unique<CountingNode>("numbers");
  auto* node = counter.get();
  model.addNode({"count", {"numbers"}, {}, Trigger::newInput()}, std::move(counter));
  std::atomic<int> notified{0};
  model.setInputListener([&](const std::string&) { ++notified; });

  constexpr int kWrites = 20000;
  std::thread writer([&] {
    for (int i = 0; i < kWrites; ++i) {
      buffer.add(i);
    }
  });
  for (int i = 0; i < 2000; ++i) {  // bounded: the writer may finish before or after
    model.step();
    clock.advance(1ms);
  }
  writer.join();
  model.step();

  EXPECT_EQ(buffer.version(), static_cast<std::uint64_t>(kWrites));
  EXPECT_EQ(notified.load(), kWrites);
  EXPECT_EQ(buffer.size(), 16u);
  EXPECT_EQ(buffer.newest()->value, kWrites - 1);
  EXPECT_GE(node->runs, 1u);
  EXPECT_EQ(model.statistics("count").errors, 0u);
  model.step();  // everything seen: no new input, no run
  EXPECT_EQ(model.statistics("count").runs, node->runs);
}
