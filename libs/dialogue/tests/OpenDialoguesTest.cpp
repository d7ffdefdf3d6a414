#include <gtest/gtest.h>

#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/dialogue/OpenDialogues.hpp"

using namespace knowteam;
using namespace knowteam::dialogue;
using namespace std::chrono_literals;

TEST(OpenDialogues, RepliesFindTheirDialogueByTheIdTheyAnswer) {
  SimulatedClock clock;
  OpenDialogues open(clock);
  auto first = open.open(1, 5s);
  auto second = open.open(2, 5s);
  SpeechAct reply;
  reply.answers = 2;
  reply.content = Status{true, "second"};
  EXPECT_TRUE(open.resolve(reply));
  EXPECT_EQ(std::get<Status>(second.get().content).reason, "second");
  EXPECT_EQ(open.size(), 1u);
  reply.answers = 99;
  EXPECT_FALSE(open.resolve(reply));
  reply.answers = 1;
  EXPECT_TRUE(open.resolve(reply));
  EXPECT_EQ(first.wait_for(0s), std::future_status::ready);
}

TEST(OpenDialogues, ADialogueWithoutReplyTimesOutOnTheClock) {
  SimulatedClock clock;
  OpenDialogues open(clock);
  auto future = open.open(7, 2s);
  clock.advance(1999ms);
  EXPECT_EQ(future.wait_for(0s), std::future_status::timeout);
  clock.advance(1ms);
  EXPECT_THROW(future.get(), DialogueTimeout);
  EXPECT_EQ(open.size(), 0u);
  SpeechAct late;
  late.answers = 7;
  EXPECT_FALSE(open.resolve(late));  // too late: dropped
}

TEST(OpenDialogues, ReopeningAnOpenIdIsRefused) {
  SimulatedClock clock;
  OpenDialogues open(clock);
  auto f = open.open(3, 1s);
  EXPECT_THROW(open.open(3, 1s), StateError);
}
