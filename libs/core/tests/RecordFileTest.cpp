#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "knowteam/core/Error.hpp"
#include "knowteam/core/RecordFile.hpp"

using namespace knowteam;
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kHeader = "knowteam-test-records 1";

class RecordFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("core-records-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    file_ = dir_ / "test.records";
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string textOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  std::string text() const { return textOf(file_); }
  void write(const std::string& text) const {
    std::ofstream(file_, std::ios::binary | std::ios::trunc) << text;
  }
  RecordFileContents read() const { return RecordFile::read(file_, kHeader); }

  // A file with the records "a", "b", ... as RecordFile writes them; returns its text.
  std::string writeRecords(const std::vector<std::string>& payloads) const {
    RecordFile f(file_, kHeader, RecordFile::read(file_, kHeader), false);
    for (const auto& p : payloads) {
      f.append(p);
    }
    return text();
  }
  // The lines of the file's text, newlines dropped.
  std::vector<std::string> lines() const {
    std::vector<std::string> out;
    std::istringstream in(text());
    for (std::string line; std::getline(in, line);) {
      out.push_back(line);
    }
    return out;
  }
  void writeLines(const std::vector<std::string>& ls) const {
    std::string t;
    for (const auto& l : ls) {
      t += l + "\n";
    }
    write(t);
  }

  fs::path dir_;
  fs::path file_;
};

}  // namespace

TEST_F(RecordFileTest, AMissingOrEmptyFileHoldsNoRecords) {
  auto c = read();
  EXPECT_TRUE(c.payloads.empty());
  EXPECT_EQ(c.nextSequence, 1u);
  EXPECT_EQ(c.goodBytes, 0u);
  EXPECT_FALSE(c.damage);
  write("");
  c = read();
  EXPECT_TRUE(c.payloads.empty());
  EXPECT_FALSE(c.damage);
}

TEST_F(RecordFileTest, RecordsReadBackInOrderWithTheirSequencesAndLines) {
  writeRecords({"{\"op\":\"add\"}", "second", ""});
  const auto ls = lines();
  ASSERT_EQ(ls.size(), 4u);
  EXPECT_EQ(ls[0], kHeader);
  // "<sequence> <crc32 of "<sequence> <payload>"> <payload>"
  EXPECT_EQ(ls[2].substr(0, 2), "2 ");
  EXPECT_EQ(ls[2].size(), 2 + 8 + 1 + std::string("second").size());
  EXPECT_EQ(ls[2].substr(11), "second");

  const auto c = read();
  EXPECT_EQ(c.payloads, (std::vector<std::string>{"{\"op\":\"add\"}", "second", ""}));
  EXPECT_EQ(c.sequences, (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(c.lines, (std::vector<std::size_t>{2, 3, 4}));
  EXPECT_EQ(c.nextSequence, 4u);
  EXPECT_EQ(c.goodBytes, fs::file_size(file_));
  EXPECT_FALSE(c.damage);
}

TEST_F(RecordFileTest, AppendingAfterAReadContinuesTheSequence) {
  writeRecords({"a", "b"});
  RecordFile f(file_, kHeader, read(), false);
  EXPECT_EQ(f.append("c"), 3u);
  EXPECT_EQ(f.nextSequence(), 4u);
  EXPECT_EQ(read().payloads, (std::vector<std::string>{"a", "b", "c"}));
}

TEST_F(RecordFileTest, SizeIsTheLengthOfTheFile) {
  RecordFile f(file_, kHeader, read(), true);
  EXPECT_EQ(f.size(), fs::file_size(file_));
  f.append("a record");
  EXPECT_EQ(f.size(), fs::file_size(file_));
  EXPECT_EQ(f.path(), file_);
}

TEST_F(RecordFileTest, AHeaderOnlyFileIsAValidEmptyFile) {
  write(std::string(kHeader) + "\n");
  const auto c = read();
  EXPECT_TRUE(c.payloads.empty());
  EXPECT_FALSE(c.damage);
  EXPECT_EQ(c.goodBytes, kHeader.size() + 1);
  RecordFile f(file_, kHeader, c, false);
  EXPECT_EQ(f.append("first"), 1u);
  EXPECT_EQ(text(), std::string(kHeader) + "\n" + lines()[1] + "\n");
}

TEST_F(RecordFileTest, BlankLinesAnywhereAreHarmless) {
  writeRecords({"a", "b", "c"});
  auto ls = lines();
  writeLines({ls[0], "", ls[1], ls[2], "", "", ls[3], "", "", ""});
  const auto c = read();
  EXPECT_EQ(c.payloads, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(c.lines, (std::vector<std::size_t>{3, 4, 7}));
  EXPECT_FALSE(c.damage) << *c.damage;
  RecordFile f(file_, kHeader, c, false);
  f.append("d");
  EXPECT_EQ(read().payloads, (std::vector<std::string>{"a", "b", "c", "d"}));
}

TEST_F(RecordFileTest, AWrongHeaderIsRefusedAtLineOneAndTheFileIsLeftAlone) {
  write("knowteam-other 3\n1 00000000 x\n");
  try {
    read();
    FAIL() << "a foreign file was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, file_.string());
    EXPECT_EQ(e.where().line, 1u);
    EXPECT_NE(std::string(e.what()).find("knowteam-other 3"), std::string::npos) << e.what();
  }
  EXPECT_EQ(text(), "knowteam-other 3\n1 00000000 x\n");
}

TEST_F(RecordFileTest, ATornHeaderCountsAsEmptyWithTheDamageNoted) {
  write("knowteam-test-rec");
  const auto c = read();
  EXPECT_TRUE(c.payloads.empty());
  ASSERT_TRUE(c.damage);
  EXPECT_NE(c.damage->find(file_.string() + ":1: torn header"), std::string::npos) << *c.damage;
  EXPECT_EQ(c.goodBytes, 0u);
  RecordFile f(file_, kHeader, c, false);
  EXPECT_EQ(textOf(*c.keptAside), "knowteam-test-rec");
  f.append("a");
  EXPECT_EQ(read().payloads, std::vector<std::string>{"a"});
}

TEST_F(RecordFileTest, ATornLastLineIsDroppedReportedAndKeptAsideBeforeTheTruncation) {
  const std::string whole = writeRecords({"a", "b", "c"});
  const std::string torn = whole.substr(0, whole.size() - 2);  // "c" and its newline cut off
  write(torn);
  const auto c = read();
  EXPECT_EQ(c.payloads, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(c.nextSequence, 3u);
  ASSERT_TRUE(c.damage);
  EXPECT_EQ(*c.damage, file_.string() +
                           ":4: torn last line (no newline: a write cut short); kept records 1-2 "
                           "(lines 2-3), dropped 1 line from line 4 on; the file as it was is "
                           "kept as " +
                           file_.string() + ".damaged-1");
  ASSERT_TRUE(c.keptAside);
  EXPECT_EQ(*c.keptAside, fs::path(file_.string() + ".damaged-1"));
  EXPECT_FALSE(fs::exists(*c.keptAside)) << "read() changes nothing";

  RecordFile f(file_, kHeader, c, false);
  EXPECT_EQ(textOf(*c.keptAside), torn);
  EXPECT_EQ(fs::file_size(file_), c.goodBytes);
  EXPECT_EQ(f.append("c again"), 3u);
  const auto again = read();
  EXPECT_EQ(again.payloads, (std::vector<std::string>{"a", "b", "c again"}));
  EXPECT_FALSE(again.damage);
}

TEST_F(RecordFileTest, ACorruptedLastRecordIsReportedAndKeptAsideNotTruncatedAway) {
  writeRecords({"a", "b", "c"});
  auto ls = lines();
  ls[3].back() = 'x';  // "c" -> "x": the checksum no longer fits
  writeLines(ls);
  const std::string damaged = text();
  const auto c = read();
  EXPECT_EQ(c.payloads, (std::vector<std::string>{"a", "b"}));
  ASSERT_TRUE(c.damage);
  EXPECT_EQ(*c.damage, file_.string() +
                           ":4: checksum mismatch; kept records 1-2 (lines 2-3), dropped 1 line "
                           "from line 4 on; the file as it was is kept as " +
                           file_.string() + ".damaged-1");
  RecordFile f(file_, kHeader, c, false);
  EXPECT_EQ(textOf(*c.keptAside), damaged);
  EXPECT_FALSE(read().damage);
}

TEST_F(RecordFileTest, ACorruptedMiddleRecordKeepsTheRecordsBeforeItAndCountsWhatIsDropped) {
  writeRecords({"a", "b", "c", "d", "e", "f", "g", "h"});
  auto ls = lines();
  ls[6].back() = 'z';  // record 6 of 8, line 7
  writeLines(ls);
  const auto c = read();
  EXPECT_EQ(c.payloads, (std::vector<std::string>{"a", "b", "c", "d", "e"}));
  ASSERT_TRUE(c.damage);
  EXPECT_EQ(*c.damage, file_.string() +
                           ":7: checksum mismatch; kept records 1-5 (lines 2-6), dropped 3 lines "
                           "from line 7 on; the file as it was is kept as " +
                           file_.string() + ".damaged-1");
  EXPECT_EQ(c.nextSequence, 6u);
}

TEST_F(RecordFileTest, TheChecksumCoversTheSequenceNumber) {
  writeRecords({"same", "same"});
  auto ls = lines();
  // Record 2's sequence number with record 1's checksum: the payloads are equal, the checksum
  // tells them apart.
  ls[2] = "2" + ls[1].substr(1);
  writeLines(ls);
  const auto c = read();
  EXPECT_EQ(c.payloads, std::vector<std::string>{"same"});
  ASSERT_TRUE(c.damage);
  EXPECT_NE(c.damage->find(":3: checksum mismatch"), std::string::npos) << *c.damage;
}

TEST_F(RecordFileTest, ADeletedMiddleRecordIsASequenceGap) {
  writeRecords({"a", "b", "c", "d"});
  auto ls = lines();
  ls.erase(ls.begin() + 2);  // record 2
  writeLines(ls);
  const auto c = read();
  EXPECT_EQ(c.payloads, std::vector<std::string>{"a"});
  ASSERT_TRUE(c.damage);
  EXPECT_EQ(*c.damage, file_.string() +
                           ":3: sequence gap: record 3 follows record 1; kept record 1 (line 2), "
                           "dropped 2 lines from line 3 on; the file as it was is kept as " +
                           file_.string() + ".damaged-1");
}

TEST_F(RecordFileTest, ARepeatedLastRecordIsOutOfSequence) {
  writeRecords({"a", "b"});
  auto ls = lines();
  ls.push_back(ls[2]);
  writeLines(ls);
  const auto c = read();
  EXPECT_EQ(c.payloads, (std::vector<std::string>{"a", "b"}));
  ASSERT_TRUE(c.damage);
  EXPECT_NE(c.damage->find(":4: sequence out of order: record 2 follows record 2"),
            std::string::npos)
      << *c.damage;
}

TEST_F(RecordFileTest, AnUnparsableLineStopsReadingThere) {
  writeRecords({"a", "b"});
  auto ls = lines();
  ls.insert(ls.begin() + 2, "garbage");
  writeLines(ls);
  auto c = read();
  EXPECT_EQ(c.payloads, std::vector<std::string>{"a"});
  ASSERT_TRUE(c.damage);
  EXPECT_NE(c.damage->find(":3: not a record (it does not start with a sequence number); kept "
                           "record 1 (line 2), dropped 2 lines from line 3 on"),
            std::string::npos)
      << *c.damage;

  writeLines({ls[0], ls[1], "2 nochecksum b"});
  c = read();
  ASSERT_TRUE(c.damage);
  EXPECT_NE(c.damage->find(":3: not a record (no checksum after the sequence number)"),
            std::string::npos)
      << *c.damage;
}

TEST_F(RecordFileTest, DamageBeforeAnyRecordKeepsNone) {
  writeLines({std::string(kHeader), "1 0000000g x"});
  const auto c = read();
  EXPECT_TRUE(c.payloads.empty());
  ASSERT_TRUE(c.damage);
  EXPECT_NE(c.damage->find(":2: not a record (no checksum after the sequence number); kept no "
                           "records, dropped 1 line from line 2 on"),
            std::string::npos)
      << *c.damage;
  EXPECT_EQ(c.goodBytes, kHeader.size() + 1);
}

TEST_F(RecordFileTest, CopiesKeptAsideTakeTheFirstFreeNumber) {
  const std::string whole = writeRecords({"a", "b"});
  for (int round = 1; round <= 2; ++round) {
    write(whole + "3 torn");
    const auto c = read();
    ASSERT_TRUE(c.keptAside);
    EXPECT_EQ(*c.keptAside, fs::path(file_.string() + ".damaged-" + std::to_string(round)));
    RecordFile f(file_, kHeader, c, false);
    EXPECT_EQ(textOf(*c.keptAside), whole + "3 torn");
  }
}

TEST_F(RecordFileTest, APayloadWithANewlineIsRefused) {
  RecordFile f(file_, kHeader, read(), false);
  EXPECT_THROW(f.append("two\nlines"), InputError);
  EXPECT_THROW(f.rewrite({"fine", "not\nfine"}, 1), InputError);
  EXPECT_TRUE(read().payloads.empty());
  EXPECT_EQ(f.append("one line"), 1u);
}

TEST_F(RecordFileTest, RewriteReplacesTheFileAndTheSequenceContinuesAfterIt) {
  RecordFile f(file_, kHeader, read(), true);
  for (const char* p : {"a", "b", "c", "d"}) {
    f.append(p);
  }
  f.rewrite({"snapshot of 1-4"}, 5);
  EXPECT_EQ(f.append("e"), 6u);
  EXPECT_EQ(f.size(), fs::file_size(file_));
  EXPECT_FALSE(fs::exists(file_.string() + ".tmp"));
  const auto c = read();
  EXPECT_EQ(c.payloads, (std::vector<std::string>{"snapshot of 1-4", "e"}));
  EXPECT_EQ(c.sequences, (std::vector<std::uint64_t>{5, 6}));
  EXPECT_EQ(c.nextSequence, 7u);
  EXPECT_FALSE(c.damage);
}

TEST_F(RecordFileTest, ARewriteToNothingLeavesAHeaderOnlyFile) {
  RecordFile f(file_, kHeader, read(), false);
  f.append("a");
  f.rewrite({}, 2);
  EXPECT_EQ(text(), std::string(kHeader) + "\n");
  EXPECT_EQ(f.append("b"), 2u);
  EXPECT_EQ(read().sequences, std::vector<std::uint64_t>{2});
}

TEST_F(RecordFileTest, AMovedFromFileAppendsNoMore) {
  RecordFile f(file_, kHeader, read(), false);
  RecordFile g = std::move(f);
  EXPECT_EQ(g.append("a"), 1u);
  EXPECT_THROW(f.append("b"), StateError);  // NOLINT(bugprone-use-after-move): on purpose
  EXPECT_EQ(read().payloads, std::vector<std::string>{"a"});
}
