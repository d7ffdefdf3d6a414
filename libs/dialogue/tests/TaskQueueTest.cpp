#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/dialogue/TaskQueue.hpp"

using namespace knowteam;
using namespace knowteam::dialogue;

namespace {

class TaskQueueTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("task-queue-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path file() const { return dir_ / "agent.tasks"; }

  std::filesystem::path dir_;
  AgentId alice = AgentId::fromName("alice");
};

Task bring(const char* colour) {
  return Task{"bring", {{"colour", colour}}};
}

}  // namespace

TEST_F(TaskQueueTest, TheSameCommandIsQueuedOnceAndKeepsItsNumber) {
  TaskQueue tasks;
  EXPECT_EQ(tasks.push(alice, 7, bring("red"), {}), 1u);
  EXPECT_EQ(tasks.push(alice, 8, bring("blue"), {}), 2u);
  EXPECT_EQ(tasks.push(alice, 7, bring("red"), {}), 1u);
  EXPECT_EQ(tasks.size(), 2u);
  ASSERT_TRUE(tasks.tryPop().has_value());
  EXPECT_EQ(tasks.push(alice, 7, bring("red"), {}), 1u) << "taken, and still not queued again";
  EXPECT_EQ(tasks.size(), 1u);
}

TEST_F(TaskQueueTest, WhatWasQueuedAndNotTakenSurvivesARestartWithItsNumber) {
  {
    TaskQueue tasks(file(), false);
    tasks.push(alice, 7, bring("red"), {});
    tasks.push(alice, 8, bring("blue"), {});
    const auto first = tasks.next();
    ASSERT_TRUE(first.has_value());
    tasks.taken(first->number);
    // Task 2 is handed on, then the agent dies before it says so: it comes again.
    EXPECT_EQ(tasks.next()->number, 2u);
  }
  TaskQueue tasks(file(), false);
  EXPECT_FALSE(tasks.damage().has_value());
  ASSERT_EQ(tasks.size(), 1u);
  const auto again = tasks.next();
  EXPECT_EQ(again->number, 2u);
  EXPECT_EQ(again->actId, 8u);
  EXPECT_EQ(again->task.parameters.at(0).second, "blue");
  EXPECT_EQ(tasks.push(alice, 7, bring("red"), {}), 1u) << "resent after the restart";
  EXPECT_EQ(tasks.push(alice, 9, bring("green"), {}), 3u);
}

TEST_F(TaskQueueTest, ARestartRewritesTheFileWithWhatIsStillNeeded) {
  {
    TaskQueue tasks(file(), false);
    for (std::uint64_t act = 1; act <= 50; ++act) {
      tasks.push(alice, act, bring("red"), {});
      tasks.tryPop();
    }
  }
  const auto before = std::filesystem::file_size(file());
  TaskQueue tasks(file(), false);
  EXPECT_LT(std::filesystem::file_size(file()), before);
  EXPECT_EQ(tasks.size(), 0u);
  EXPECT_EQ(tasks.push(alice, 50, bring("red"), {}), 50u);
  EXPECT_EQ(tasks.push(alice, 51, bring("red"), {}), 51u);
}

TEST_F(TaskQueueTest, ARecordThatIsNoTaskIsRefusedWithItsLine) {
  {
    TaskQueue tasks(file(), false);
    tasks.push(alice, 1, bring("red"), {});
  }
  RecordFile raw(file(), "knowteam-task-log 1", RecordFile::read(file(), "knowteam-task-log 1"),
                 false);
  raw.append(R"({"op":"frob"})");
  try {
    TaskQueue tasks(file(), false);
    FAIL() << "an unknown record";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("agent.tasks"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("frob"), std::string::npos) << e.what();
  }
}
