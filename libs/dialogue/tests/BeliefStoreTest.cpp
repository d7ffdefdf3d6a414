#include <gtest/gtest.h>

#include "knowteam/dialogue/BeliefStore.hpp"

using namespace knowteam;
using namespace knowteam::dialogue;
using namespace std::chrono_literals;

namespace {
TimePoint at(Duration d) {
  return TimePoint{} + d;
}
Clingo::Symbol lit(const char* text) {
  return Clingo::parse_term(text);
}
}  // namespace

TEST(BeliefStore, TheFreshestBeliefAboutASubjectWins) {
  BeliefStore beliefs(60s);
  const AgentId me(1), mate(2);
  beliefs.told(lit("at(cup1,kitchen)"), mate, at(10s));
  beliefs.perceive(lit("at(cup1,office)"), me, at(20s));
  beliefs.told(lit("at(cup1,hall)"), mate, at(15s));  // older than the perception: loses
  beliefs.told(lit("at(cup2,hall)"), mate, at(15s));
  const auto now = beliefs.current(at(21s));
  ASSERT_EQ(now.size(), 2u);
  EXPECT_EQ(now[0].literal.to_string(), "at(cup1,office)");
  EXPECT_TRUE(now[0].perceived);
  EXPECT_EQ(now[1].literal.to_string(), "at(cup2,hall)");
  EXPECT_EQ(now[1].source, mate);
}

TEST(BeliefStore, StaleBeliefsAgeOut) {
  BeliefStore beliefs(30s);
  beliefs.told(lit("at(cup1,kitchen)"), AgentId(2), at(0s));
  EXPECT_EQ(beliefs.current(at(30s)).size(), 1u);
  EXPECT_TRUE(beliefs.current(at(31s)).empty());
}

TEST(BeliefStore, AtEqualTimesPerceptionBeatsHearsay) {
  BeliefStore beliefs(30s);
  beliefs.told(lit("at(cup1,kitchen)"), AgentId(2), at(5s));
  beliefs.perceive(lit("-at(cup1,kitchen)"), AgentId(1), at(5s));
  const auto now = beliefs.current(at(5s));
  ASSERT_EQ(now.size(), 1u);
  EXPECT_TRUE(now[0].perceived);
}
