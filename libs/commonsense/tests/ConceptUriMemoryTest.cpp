// The id -> URI memory of a store's queries: look-ups across growth, the capacity, clearing.
#include <gtest/gtest.h>

#include <string>

#include "../src/ConceptUriMemory.hpp"

namespace knowteam::commonsense {
namespace {

std::string uriOf(std::int64_t id) {
  return "/c/en/concept" + std::to_string(id) + (id % 3 == 0 ? "/n/wn/artifact" : "");
}

TEST(ConceptUriMemory, FindsWhatItRemembersAcrossGrowth) {
  ConceptUriMemory memory(100000);
  std::string out = "untouched";
  EXPECT_FALSE(memory.find(1, out));
  EXPECT_EQ(out, "untouched");
  for (std::int64_t id = 1; id <= 5000; ++id) {
    memory.remember(id * 7, uriOf(id * 7));  // sparse ids collide more than dense ones
  }
  EXPECT_EQ(memory.size(), 5000u);
  for (std::int64_t id = 1; id <= 5000; ++id) {
    ASSERT_TRUE(memory.find(id * 7, out)) << id;
    EXPECT_EQ(out, uriOf(id * 7));
    EXPECT_FALSE(memory.find(id * 7 + 1, out));
  }
  memory.remember(1, "");  // an empty URI is remembered as such
  ASSERT_TRUE(memory.find(1, out));
  EXPECT_EQ(out, "");
}

TEST(ConceptUriMemory, StopsAtItsCapacityAndForgetsOnClear) {
  ConceptUriMemory memory(3);
  for (std::int64_t id = 1; id <= 5; ++id) {
    memory.remember(id, uriOf(id));
  }
  EXPECT_EQ(memory.size(), 3u);
  std::string out;
  EXPECT_TRUE(memory.find(3, out));
  EXPECT_FALSE(memory.find(4, out));
  memory.clear();
  EXPECT_EQ(memory.size(), 0u);
  EXPECT_FALSE(memory.find(1, out));
  memory.remember(4, uriOf(4));
  ASSERT_TRUE(memory.find(4, out));
  EXPECT_EQ(out, uriOf(4));
}

}  // namespace
}  // namespace knowteam::commonsense
