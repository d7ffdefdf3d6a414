#include <gtest/gtest.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/dialogue/RateLimiter.hpp"

using namespace knowteam;
using namespace knowteam::dialogue;
using namespace std::chrono_literals;

namespace {
const AgentId kMate = AgentId::fromName("donatello");
const AgentId kAlice = AgentId::fromName("alice");
}  // namespace

TEST(RateLimiter, APeerMaySendItsBurstAtOnceThenOneATokenAtATime) {
  SimulatedClock clock;
  RateLimiter limiter(clock, RateLimit{2, 3});
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(limiter.admit(kMate)) << i;
  }
  EXPECT_FALSE(limiter.admit(kMate));
  clock.advance(250ms);  // half a token
  EXPECT_FALSE(limiter.admit(kMate));
  clock.advance(250ms);
  EXPECT_TRUE(limiter.admit(kMate));
  EXPECT_FALSE(limiter.admit(kMate));
  clock.advance(1h);  // tokens come back up to the burst, no further
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(limiter.admit(kMate)) << i;
  }
  EXPECT_FALSE(limiter.admit(kMate));
}

TEST(RateLimiter, EveryPeerHasABucketOfItsOwn) {
  SimulatedClock clock;
  RateLimiter limiter(clock, RateLimit{1, 1});
  EXPECT_TRUE(limiter.admit(kMate));
  EXPECT_FALSE(limiter.admit(kMate));
  EXPECT_TRUE(limiter.admit(kAlice));
}

TEST(RateLimiter, ARateOfZeroLimitsNothing) {
  SimulatedClock clock;
  RateLimiter limiter(clock, RateLimit{0, 0});
  for (int i = 0; i < 1000; ++i) {
    ASSERT_TRUE(limiter.admit(kMate));
  }
}

TEST(RateLimiter, ANegativeRateOrABurstBelowOneIsRefused) {
  SimulatedClock clock;
  EXPECT_THROW(RateLimiter(clock, RateLimit{-1, 10}), InputError);
  EXPECT_THROW(RateLimiter(clock, RateLimit{5, 0.5}), InputError);
}
