#include <gtest/gtest.h>

#include "knowteam/core/Logger.hpp"

using namespace knowteam;

TEST(Logger, AgentsInOneProcessLogUnderTheirOwnNames) {
  auto sink = std::make_shared<MemorySink>();
  const Logger leonardo("leonardo", sink);
  const Logger donatello("donatello", sink);
  leonardo.child("kb").info("grounded {} rules", 12);
  donatello.child("engine").warn("agent {} timed out", 7);

  const auto records = sink->records();
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].name, "leonardo/kb");
  EXPECT_EQ(records[0].message, "grounded 12 rules");
  EXPECT_EQ(records[0].level, LogLevel::Info);
  EXPECT_EQ(records[1].name, "donatello/engine");
  EXPECT_EQ(records[1].level, LogLevel::Warn);
}

TEST(Logger, LevelsFilter) {
  auto sink = std::make_shared<MemorySink>();
  Logger log("a", sink, LogLevel::Warn);
  log.debug("hidden");
  log.info("hidden");
  log.error("shown");
  EXPECT_EQ(sink->count("hidden"), 0u);
  EXPECT_EQ(sink->count("shown"), 1u);
  log.setLevel(LogLevel::Off);
  log.error("also hidden");
  EXPECT_EQ(sink->records().size(), 1u);
  EXPECT_EQ(log.child("x").level(), LogLevel::Off);
}

TEST(Logger, DefaultLoggerDiscards) {
  const Logger log;
  EXPECT_FALSE(log.enabled(LogLevel::Error));
  log.error("nowhere");  // must not crash
}

TEST(Logger, LevelNamesRoundTrip) {
  for (auto level : {LogLevel::Trace, LogLevel::Debug, LogLevel::Info, LogLevel::Warn,
                     LogLevel::Error, LogLevel::Off}) {
    EXPECT_EQ(parseLogLevel(toString(level)), level);
  }
  EXPECT_FALSE(parseLogLevel("loud").has_value());
}
