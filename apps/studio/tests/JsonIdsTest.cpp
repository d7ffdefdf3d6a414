#include <gtest/gtest.h>

#include "knowteam/studio/JsonIds.hpp"

namespace knowteam::studio {
namespace {

using nlohmann::json;

TEST(JsonIdsTest, IdsBeyondADoublesIntegersTravelAsStringsAndComeBackUnchanged) {
  const json plan = {{"id", 1234567890123456789LL},
                     {"name", "Patrol"},
                     {"states", {{{"id", -1234567890123456789LL}, {"entryPoint", 42}}}},
                     {"big", 18446744073709551615ULL},
                     {"small", 9007199254740992LL}};
  const json sent = toBrowser(plan);
  EXPECT_EQ(sent["id"], "1234567890123456789");
  EXPECT_EQ(sent["states"][0]["id"], "-1234567890123456789");
  EXPECT_EQ(sent["states"][0]["entryPoint"], 42);
  EXPECT_EQ(sent["big"], "18446744073709551615");
  EXPECT_EQ(sent["small"], 9007199254740992LL);  // 2^53 itself is exact in a double
  EXPECT_EQ(fromBrowser(sent), plan);
}

TEST(JsonIdsTest, TextStaysTextAndShortDigitStringsStayStrings) {
  const json doc = {{"name", "1234567890123456789"},
                    {"comment", "1234567890123456789"},
                    {"ref", "Other.pml#1234567890123456789"},
                    {"short", "123"},
                    {"huge", "123456789012345678901234"}};
  EXPECT_EQ(fromBrowser(doc), doc);
  EXPECT_EQ(toBrowser(doc), doc);
}

}  // namespace
}  // namespace knowteam::studio
