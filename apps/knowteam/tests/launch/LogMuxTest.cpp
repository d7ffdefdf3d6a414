#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <unistd.h>

#include "knowteam/core/Error.hpp"
#include "launch/FileDescriptor.hpp"
#include "launch/LogMux.hpp"

using namespace knowteam;
using namespace knowteam::launch;
using ::testing::HasSubstr;

namespace {

class LogMuxTest : public ::testing::Test {
 protected:
  std::ostringstream out_;
  std::ostringstream err_;
};

}  // namespace

TEST_F(LogMuxTest, PrefixesEveryCompleteLineWithTheNameOfItsSource) {
  LogMux log(out_, err_, false, false);
  const auto alpha = log.addSource("alpha");
  const auto beta = log.addSource("beta");
  log.write(alpha, OutputStream::out, "one\ntwo\n");
  log.write(beta, OutputStream::out, "three\n");
  log.note("started alpha (pid 1)");
  EXPECT_EQ(out_.str(), "[alpha] one\n[alpha] two\n[beta] three\n[launch] started alpha (pid 1)\n");
  EXPECT_EQ(err_.str(), "");
}

TEST_F(LogMuxTest, KeepsAPartialLineUntilItsNewlineArrives) {
  LogMux log(out_, err_, false, false);
  const auto alpha = log.addSource("alpha");
  const auto beta = log.addSource("beta");
  log.write(alpha, OutputStream::out, "hel");
  log.write(beta, OutputStream::out, "be");
  EXPECT_EQ(out_.str(), "");
  log.write(alpha, OutputStream::out, "lo\nwor");
  log.write(beta, OutputStream::out, "ta\n");
  EXPECT_EQ(out_.str(), "[alpha] hello\n[beta] beta\n");
}

TEST_F(LogMuxTest, FlushPrintsWhatWaitsWithoutANewline) {
  LogMux log(out_, err_, false, false);
  const auto alpha = log.addSource("alpha");
  log.write(alpha, OutputStream::out, "last words");
  log.flush(alpha, OutputStream::out);
  log.flush(alpha, OutputStream::out);  // nothing waits any more
  EXPECT_EQ(out_.str(), "[alpha] last words\n");
}

TEST_F(LogMuxTest, WritesStandardErrorLinesToTheErrorStreamOnTheirOwn) {
  LogMux log(out_, err_, false, false);
  const auto alpha = log.addSource("alpha");
  log.write(alpha, OutputStream::err, "warn");
  log.write(alpha, OutputStream::out, "info\n");
  log.write(alpha, OutputStream::err, "ing\r\n");
  EXPECT_EQ(out_.str(), "[alpha] info\n");
  EXPECT_EQ(err_.str(), "[alpha] warning\n");
}

TEST_F(LogMuxTest, ColoursOnlyThePrefixAndEachSourceInItsOwnColour) {
  LogMux log(out_, err_, true, false);
  const auto alpha = log.addSource("alpha");
  const auto beta = log.addSource("beta");
  log.write(alpha, OutputStream::out, "a\n");
  log.write(beta, OutputStream::out, "b\n");
  log.write(beta, OutputStream::err, "e\n");
  EXPECT_EQ(out_.str(), "\x1b[36m[alpha]\x1b[0m a\n\x1b[32m[beta]\x1b[0m b\n");
  EXPECT_EQ(err_.str(), "[beta] e\n");
}

TEST_F(LogMuxTest, PrintsAnOverlongLineInPieces) {
  LogMux log(out_, err_, false, false);
  const auto alpha = log.addSource("alpha");
  log.write(alpha, OutputStream::out, std::string(LogMux::kMaxLine + 10, 'x'));
  EXPECT_EQ(out_.str(), "[alpha] " + std::string(LogMux::kMaxLine, 'x') + "\n");
  log.flush(alpha, OutputStream::out);
  EXPECT_THAT(out_.str(), ::testing::EndsWith("\n[alpha] xxxxxxxxxx\n"));
}

TEST(ColorMode, FollowsTheOptionAndLeavesAPipeUncolouredByDefault) {
  int ends[2];
  ASSERT_EQ(::pipe(ends), 0);
  const FileDescriptor read(ends[0]);
  const FileDescriptor write(ends[1]);
  EXPECT_FALSE(colorWanted(ColorMode::automatic, write.get()));
  EXPECT_TRUE(colorWanted(ColorMode::always, write.get()));
  EXPECT_FALSE(colorWanted(ColorMode::never, write.get()));
  EXPECT_EQ(parseColorMode("auto"), ColorMode::automatic);
  EXPECT_EQ(parseColorMode("always"), ColorMode::always);
  EXPECT_EQ(parseColorMode("never"), ColorMode::never);
  EXPECT_THROW(parseColorMode("purple"), InputError);
}
