#include <gtest/gtest.h>

#include <string>

#include "knowteam/core/RingBuffer.hpp"

using namespace knowteam;
using namespace std::chrono_literals;

namespace {
TimePoint at(Duration d) {
  return TimePoint{} + d;
}
}  // namespace

TEST(RingBuffer, KeepsAtMostCapacityEntriesNewestFirst) {
  RingBuffer<int> buffer(3);
  EXPECT_TRUE(buffer.empty());
  for (int i = 1; i <= 5; ++i) {
    buffer.add(at(i * 1s), i);
  }
  EXPECT_EQ(buffer.capacity(), 3u);
  ASSERT_EQ(buffer.size(), 3u);
  EXPECT_EQ(buffer.at(0).value, 5);
  EXPECT_EQ(buffer.at(1).value, 4);
  EXPECT_EQ(buffer.at(2).value, 3);
  EXPECT_EQ(buffer.at(0).time, at(5s));
  EXPECT_THROW((void)buffer.at(3), std::out_of_range);
}

TEST(RingBuffer, EntriesExpireByAge) {
  RingBuffer<std::string> buffer(10, 2s);
  buffer.add(at(1s), "old");
  buffer.add(at(3s), "mid");
  buffer.add(at(4s), "new");

  const auto valid = buffer.valid(at(5s));  // "old" is 4 s old
  ASSERT_EQ(valid.size(), 2u);
  EXPECT_EQ(valid[0].value, "new");
  EXPECT_EQ(valid[1].value, "mid");

  ASSERT_NE(buffer.newestValid(at(6s)), nullptr);
  EXPECT_EQ(buffer.newestValid(at(6s))->value, "new");
  EXPECT_EQ(buffer.newestValid(at(6s) + 1ms), nullptr);
}

TEST(RingBuffer, WithoutMaxAgeNothingExpires) {
  RingBuffer<int> buffer(2);
  buffer.add(at(0s), 7);
  EXPECT_NE(buffer.newestValid(at(10000s)), nullptr);
}

TEST(RingBuffer, FindsTheNewestEntryAtOrBeforeATime) {
  RingBuffer<int> buffer(4);
  buffer.add(at(1s), 1);
  buffer.add(at(2s), 2);
  buffer.add(at(3s), 3);
  ASSERT_NE(buffer.atOrBefore(at(2500ms), at(3s)), nullptr);
  EXPECT_EQ(buffer.atOrBefore(at(2500ms), at(3s))->value, 2);
  EXPECT_EQ(buffer.atOrBefore(at(500ms), at(3s)), nullptr);
}

TEST(RingBuffer, ClearEmptiesAndZeroCapacityIsRefused) {
  RingBuffer<int> buffer(2);
  buffer.add(at(1s), 1);
  buffer.clear();
  EXPECT_TRUE(buffer.empty());
  EXPECT_EQ(buffer.newestValid(at(1s)), nullptr);
  buffer.add(at(2s), 2);
  EXPECT_EQ(buffer.at(0).value, 2);
  EXPECT_THROW(RingBuffer<int>(0), std::invalid_argument);
}
