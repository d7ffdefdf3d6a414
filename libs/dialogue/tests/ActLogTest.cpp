#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/dialogue/ActLog.hpp"

using namespace knowteam;
using namespace knowteam::dialogue;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

constexpr std::int64_t kSecond = 1'000'000'000;
constexpr std::int64_t kStart = 1'800'000'000 * kSecond;  // a wall-clock time, ns since 1970
const AgentId kAlice = AgentId::fromName("alice");
const AgentId kRobot = AgentId::fromName("leonardo");

SpeechAct command(std::uint64_t id, std::int64_t timeNs) {
  return SpeechAct{id, 0, kAlice, {kRobot}, Performative::Command, timeNs, Task{"bring", {}}};
}
SpeechAct query(std::uint64_t id, std::int64_t timeNs) {
  return SpeechAct{id, 0, kAlice, {kRobot}, Performative::Query, timeNs, FilterRequest{"cup(X)"}};
}
SpeechAct statusReply(const SpeechAct& request, std::string reason) {
  return SpeechAct{request.id + 1000,
                   request.id,
                   kRobot,
                   {kAlice},
                   Performative::Inform,
                   request.timeNs + kSecond,
                   Status{true, std::move(reason)}};
}

class ActLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dialogue-actlog-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    file_ = dir_ / "robot.acts";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  fs::path file_;
};

}  // namespace

TEST_F(ActLogTest, AReplyIsFoundAgainBySenderAndActId) {
  ActLog log({}, 10min, kStart);
  const SpeechAct request = command(7, kStart);
  const SpeechAct reply = statusReply(request, "queued as task 1");
  log.record(kAlice, request, reply, kStart);
  const auto again = log.replyTo(kAlice, 7);
  ASSERT_TRUE(again);
  EXPECT_EQ(encode(*again), encode(reply));
  EXPECT_FALSE(log.replyTo(kRobot, 7)) << "act ids are per sender";
  EXPECT_FALSE(log.replyTo(kAlice, 8));
  EXPECT_EQ(log.size(), 1u);
  EXPECT_EQ(log.fileBytes(), 0u) << "in memory only";
}

TEST_F(ActLogTest, RepliesSurviveARestart) {
  const SpeechAct request = command(7, kStart);
  const SpeechAct reply = statusReply(request, "queued as task 1");
  {
    ActLog log(file_, 10min, kStart, false);
    log.record(kAlice, request, reply, kStart + kSecond);
    log.record(kAlice, query(8, kStart), statusReply(query(8, kStart), "an answer"), kStart);
  }
  ActLog log(file_, 10min, kStart + 60 * kSecond, false);
  EXPECT_EQ(log.size(), 2u);
  ASSERT_TRUE(log.replyTo(kAlice, 7));
  EXPECT_EQ(encode(*log.replyTo(kAlice, 7)), encode(reply));
  EXPECT_FALSE(log.damage());
}

TEST_F(ActLogTest, ActsSealedBeforeTheWindowAreForgottenAlsoAcrossARestart) {
  {
    ActLog log(file_, 10min, kStart, false);
    log.record(kAlice, command(1, kStart), statusReply(command(1, kStart), "one"), kStart);
    const std::int64_t later = kStart + 5 * 60 * kSecond;
    log.record(kAlice, command(2, later), statusReply(command(2, later), "two"), later);
    log.forgetOld(kStart + 10 * 60 * kSecond);  // act 1 is exactly 10 min old: still inside
    EXPECT_EQ(log.size(), 2u);
    log.forgetOld(kStart + 10 * 60 * kSecond + 1);
    EXPECT_FALSE(log.replyTo(kAlice, 1));
    EXPECT_TRUE(log.replyTo(kAlice, 2));
  }
  ActLog log(file_, 10min, kStart + 16 * 60 * kSecond, false);
  EXPECT_EQ(log.size(), 0u);
}

TEST_F(ActLogTest, TheLatestTimeItKnewSurvivesARestart) {
  {
    ActLog log(file_, 10min, kStart, false);
    log.record(kAlice, command(1, kStart), statusReply(command(1, kStart), "one"),
               kStart + 30 * kSecond);
  }
  // The wall clock stepped back a minute while the agent was down.
  const ActLog log(file_, 10min, kStart - 30 * kSecond, false);
  EXPECT_EQ(log.latestNs(), kStart + 30 * kSecond);
}

TEST_F(ActLogTest, TheFileIsRewrittenOnceMostOfItIsForgotten) {
  ActLog log(file_, 1s, kStart, false);
  const std::string big(8000, 'x');  // a long reason: a few hundred records fill a megabyte
  std::int64_t now = kStart;
  std::uint64_t id = 1;
  std::uintmax_t largest = 0;
  for (int round = 0; round < 600; ++round, now += kSecond / 4) {
    log.record(kAlice, command(id, now), statusReply(command(id, now), big), now);
    ++id;
    log.forgetOld(now);
    largest = std::max(largest, log.fileBytes());
  }
  // A second holds about four acts; the file never grows much past the megabyte it may reach.
  EXPECT_LE(log.size(), 5u);
  EXPECT_LT(largest, ActLog::kCompactFromBytes + 64 * 1024);
  EXPECT_EQ(log.fileBytes(), fs::file_size(file_));
  const std::size_t remembered = log.size();
  const ActLog reopened(file_, 1s, now - kSecond / 4, false);
  EXPECT_EQ(reopened.size(), remembered);
  EXPECT_TRUE(reopened.replyTo(kAlice, id - 1));
  EXPECT_FALSE(reopened.damage());
}

TEST_F(ActLogTest, ADamagedFileIsKeptAsideAndWhatCameBeforeTheDamageIsRemembered) {
  {
    ActLog log(file_, 10min, kStart, false);
    for (std::uint64_t id = 1; id <= 3; ++id) {
      log.record(kAlice, command(id, kStart), statusReply(command(id, kStart), "ok"), kStart);
    }
  }
  std::string text;
  {
    std::ifstream in(file_, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(file_, std::ios::binary | std::ios::trunc) << text.substr(0, text.size() - 5);
  const ActLog log(file_, 10min, kStart, false);
  ASSERT_TRUE(log.damage());
  EXPECT_NE(log.damage()->find("torn last line"), std::string::npos) << *log.damage();
  EXPECT_TRUE(fs::exists(file_.string() + ".damaged-1"));
  EXPECT_EQ(log.size(), 2u);
  EXPECT_TRUE(log.replyTo(kAlice, 2));
  EXPECT_FALSE(log.replyTo(kAlice, 3));
}

TEST_F(ActLogTest, ARecordThatIsNoActIsRefusedWithItsLine) {
  std::ofstream(file_) << "knowteam-act-log 1\n";
  {
    RecordFile f(file_, "knowteam-act-log 1", RecordFile::read(file_, "knowteam-act-log 1"), false);
    f.append("{\"sender\": 1}");
  }
  try {
    ActLog log(file_, 10min, kStart, false);
    FAIL() << "read a record without an act";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, file_.string());
    EXPECT_EQ(e.where().line, 2u);
  }
}
