#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <unordered_set>

#include "knowteam/core/AgentId.hpp"

using namespace knowteam;

TEST(AgentId, TextRoundTrip) {
  for (std::uint64_t v : {1ULL, 42ULL, 18446744073709551615ULL}) {
    const AgentId id(v);
    const auto back = AgentId::parse(id.toString());
    ASSERT_TRUE(back.has_value()) << id.toString();
    EXPECT_EQ(*back, id);
  }
}

TEST(AgentId, BytesRoundTrip) {
  const AgentId id(0x0102030405060708ULL);
  const auto bytes = id.toBytes();
  EXPECT_EQ(bytes[0], 0x08);  // little-endian on the wire
  EXPECT_EQ(AgentId::fromBytes(bytes), id);
}

TEST(AgentId, ParseRejectsWhatIsNotAnId) {
  for (const char* bad : {"", "abc", "12x", "-1", " 1", "18446744073709551616"}) {
    EXPECT_FALSE(AgentId::parse(bad).has_value()) << '"' << bad << '"';
  }
}

TEST(AgentId, NamesGiveStableDistinctIds) {
  EXPECT_EQ(AgentId::fromName("leonardo"), AgentId::fromName("leonardo"));
  EXPECT_NE(AgentId::fromName("leonardo"), AgentId::fromName("donatello"));
  EXPECT_TRUE(AgentId::fromName("").valid());
  // FNV-1a 64 of "a", fixed so that ids stay the same across versions and machines.
  EXPECT_EQ(AgentId::fromName("a").value(), 0xaf63dc4c8601ec8cULL);
}

TEST(AgentId, OrderedHashedAndPrinted) {
  std::set<AgentId> ordered{AgentId(3), AgentId(1), AgentId(2)};
  EXPECT_EQ(ordered.begin()->value(), 1u);
  std::unordered_set<AgentId> hashed{AgentId(1), AgentId(1)};
  EXPECT_EQ(hashed.size(), 1u);
  std::ostringstream os;
  os << AgentId(17);
  EXPECT_EQ(os.str(), "17");
  EXPECT_FALSE(AgentId().valid());
}
