#include <gtest/gtest.h>

#include <atomic>

#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/dialogue/AdmissionControl.hpp"

using namespace knowteam;
using namespace knowteam::dialogue;
using namespace std::chrono_literals;

namespace {

constexpr std::int64_t kSecond = 1'000'000'000;
constexpr std::int64_t kStart = 1'800'000'000 * kSecond;
const Peer kAlice{AgentId::fromName("alice"), "alice", {}, PeerRole::Human};
const AgentId kRobot = AgentId::fromName("leonardo");

struct Admissions {
  explicit Admissions(RateLimit rate = {}) {
    AdmissionOptions options;
    options.rate = rate;
    control.emplace(
        clock, [this] { return now.load(); }, options);
  }
  SpeechAct request(std::uint64_t id, std::int64_t timeNs) const {
    return SpeechAct{id, 0, kAlice.id, {kRobot}, Performative::Command, timeNs, Task{"bring", {}}};
  }
  SpeechAct replyTo(const SpeechAct& r) const {
    return SpeechAct{r.id + 1,
                     r.id,
                     kRobot,
                     {kAlice.id},
                     Performative::Inform,
                     now.load(),
                     Status{true, "queued"}};
  }

  SimulatedClock clock;
  std::atomic<std::int64_t> now{kStart};
  std::optional<AdmissionControl> control;
};

using Verdict = Admission::Verdict;

}  // namespace

TEST(AdmissionControl, ActsSealedOutsideTheWindowOrTooFarAheadAreDroppedAndCounted) {
  Admissions a;
  EXPECT_EQ(a.control->admitRequest(a.request(1, kStart - 10 * 60 * kSecond), kAlice).verdict,
            Verdict::Admitted);
  const Admission old = a.control->admitRequest(a.request(2, kStart - 11 * 60 * kSecond), kAlice);
  EXPECT_EQ(old.verdict, Verdict::Stale);
  EXPECT_EQ(old.reason, "sealed 660.0 s ago, before the 600 s freshness window");
  EXPECT_EQ(a.control->admitRequest(a.request(3, kStart + 30 * kSecond), kAlice).verdict,
            Verdict::Admitted);
  const Admission ahead = a.control->admitRequest(a.request(4, kStart + 31 * kSecond), kAlice);
  EXPECT_EQ(ahead.verdict, Verdict::Stale);
  EXPECT_EQ(ahead.reason, "sealed 31.0 s ahead of this agent's clock, more than the 30 s allowed");
  EXPECT_FALSE(a.control->admitReply(a.request(5, kStart - 11 * 60 * kSecond), kAlice));
  EXPECT_TRUE(a.control->admitReply(a.request(6, kStart), kAlice));
  EXPECT_EQ(a.control->staleDropped(), 3u);
}

TEST(AdmissionControl, ARequestSeenBeforeGetsItsOriginalReplyEvenOverTheRate) {
  Admissions a(RateLimit{1, 1});
  const SpeechAct first = a.request(1, kStart);
  ASSERT_EQ(a.control->admitRequest(first, kAlice).verdict, Verdict::Admitted);
  const SpeechAct reply = a.replyTo(first);
  a.control->answered(first, kAlice, reply);
  // The bucket is empty now, but a resend must get the reply its sender may not have heard.
  const Admission again = a.control->admitRequest(first, kAlice);
  ASSERT_EQ(again.verdict, Verdict::Duplicate);
  EXPECT_EQ(encode(*again.reply), encode(reply));
  const Admission other = a.control->admitRequest(a.request(2, kStart), kAlice);
  EXPECT_EQ(other.verdict, Verdict::RateLimited);
  EXPECT_EQ(other.reason.rfind("rate limit: alice sent more than 1 requests a second", 0), 0u)
      << other.reason;
  EXPECT_EQ(a.control->duplicatesAnswered(), 1u);
  EXPECT_EQ(a.control->rateLimited(), 1u);
}

TEST(AdmissionControl, ARequestIsRememberedUntilItLeavesTheWindow) {
  Admissions a(RateLimit{0, 0});
  const SpeechAct first = a.request(1, kStart);
  a.control->answered(first, kAlice, a.replyTo(first));
  a.now = kStart + 10 * 60 * kSecond;
  EXPECT_EQ(a.control->admitRequest(first, kAlice).verdict, Verdict::Duplicate);
  a.now = kStart + 10 * 60 * kSecond + 1;
  EXPECT_EQ(a.control->admitRequest(first, kAlice).verdict, Verdict::Stale);
  EXPECT_EQ(a.control->actLog().size(), 0u);
}

TEST(AdmissionControl, AWallClockThatStepsBackDoesNotReopenTheWindow) {
  Admissions a(RateLimit{0, 0});
  const SpeechAct first = a.request(1, kStart);
  a.control->answered(first, kAlice, a.replyTo(first));
  a.now = kStart + 11 * 60 * kSecond;  // forgotten: outside the window
  EXPECT_EQ(a.control->admitRequest(first, kAlice).verdict, Verdict::Stale);
  a.now = kStart + 5 * 60 * kSecond;  // the clock stepped back six minutes
  EXPECT_EQ(a.control->admitRequest(first, kAlice).verdict, Verdict::Stale);
}
