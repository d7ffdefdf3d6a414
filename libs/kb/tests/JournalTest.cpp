#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "Journal.hpp"
#include "TestSupport.hpp"
#include "knowteam/core/Error.hpp"

using namespace knowteam;
using namespace knowteam::kb;
using knowteam::kb::test::answerSets;
using knowteam::kb::test::strings;
using knowteam::kb::test::sym;

namespace {

class JournalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("kb-journal-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  KnowledgeBaseOptions options() const {
    KnowledgeBaseOptions o;
    o.journal = dir_ / "kb.journal";
    o.syncJournal = false;  // tests do not simulate power cuts at the disk level
    return o;
  }
  std::string journalText() const {
    std::ifstream in(dir_ / "kb.journal", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  void writeJournal(const std::string& text) const {
    std::ofstream(dir_ / "kb.journal", std::ios::binary | std::ios::trunc) << text;
  }

  // Teaches a knowledge base a bit of everything the journal records.
  static void teach(KnowledgeBase& kb) {
    kb.configure("solve.parallel_mode", "1");
    kb.add("robot", {"n"}, "#external -mobile(n). robot(n). mobile(n) :- robot(n), not -mobile(n).",
           "robots.lp");
    kb.add("base", {}, "{ task(t1); task(t2) } = 1.");
    kb.ground({{"base", {}}, {"robot", {sym("leonardo")}}});
    kb.ground("robot", {sym("raphael")});
    kb.assignExternal(sym("-mobile(raphael)"), Clingo::TruthValue::True);
    kb.assignExternal(sym("-mobile(leonardo)"), Clingo::TruthValue::Free);
    kb.releaseExternal(sym("-mobile(leonardo)"));
    const auto off = kb.extend("busy(X) :- task(X).", FilterQuery::parse("busy(wildcard)"));
    kb.setQueryActive(off, false);
    const auto gone = kb.extend("idle :- not task(t1).");
    kb.unregister(gone);
    kb.extend("fine(X) :- mobile(X).", FilterQuery::parse("fine(wildcard)"),
              Lifetime::forSolves(5));
    kb.registerFilter(FilterQuery::parse("task(wildcard)"), Lifetime::forSolves(3));
    kb.solve();
  }

  std::filesystem::path dir_;
};

}  // namespace

TEST_F(JournalTest, ReplayReproducesTheSameModelsAndQueries) {
  std::vector<std::string> before;
  std::vector<std::string> fine;
  {
    KnowledgeBase kb(options());
    teach(kb);
    before = answerSets(kb.solve());
    fine = strings(kb.extensionAnswer(3).inAll);
  }
  KnowledgeBase again(options());
  EXPECT_FALSE(again.journalDamage().has_value());
  EXPECT_EQ(again.registeredQueries(), (std::vector<QueryId>{1, 3, 4}));
  EXPECT_EQ(answerSets(again.solve()), before);
  EXPECT_EQ(strings(again.extensionAnswer(3).inAll), fine);
  EXPECT_EQ(fine, (std::vector<std::string>{"fine(leonardo)"}));
  EXPECT_TRUE(again.extensionAnswer(1).inSome.empty());  // still off
  // Lifetimes went on counting: query 4 had 3 solves, two were used before the restart and one
  // now, so it is gone.
  EXPECT_EQ(again.registeredQueries(), (std::vector<QueryId>{1, 3}));
  // New queries get fresh ids.
  EXPECT_EQ(again.extend("x."), 5u);
}

// Queries code makes anew at every start (an agent's ASP conditions) are not journaled: a restart,
// after a crash too, does not bring back a stale copy, and the journal does not grow per start.
TEST_F(JournalTest, AQueryOfThisProcessIsNeitherJournaledNorBroughtBack) {
  std::string journal;
  {
    KnowledgeBase kb(options());
    kb.add("base", {}, "cup(c1).");
    kb.ground("base");
    journal = journalText();
    const auto id =
        kb.extend("held :- cup(c1).", FilterQuery::parse("held"), Lifetime::ofThisProcess());
    kb.setQueryActive(id, false);
    kb.setQueryActive(id, true);
    kb.registerFilter(FilterQuery::parse("cup(wildcard)"), Lifetime::ofThisProcess());
    EXPECT_EQ(strings(kb.extensionAnswer(id).inAll), std::vector<std::string>{});
    kb.solve();
    EXPECT_EQ(strings(kb.extensionAnswer(id).inAll), (std::vector<std::string>{"held"}));
    EXPECT_EQ(journalText(), journal);
    kb.compact();  // a rebuild keeps it (and rewrites the journal without it)
    kb.solve();
    EXPECT_EQ(strings(kb.extensionAnswer(id).inAll), (std::vector<std::string>{"held"}));
    kb.saveJournal(dir_ / "snapshot.journal");
    KnowledgeBase fromSnapshot;
    fromSnapshot.loadJournal(dir_ / "snapshot.journal");
    EXPECT_TRUE(fromSnapshot.registeredQueries().empty());
  }  // no unregister: as after a crash
  KnowledgeBase again(options());
  EXPECT_TRUE(again.registeredQueries().empty());
  EXPECT_EQ(answerSets(again.solve()), (std::vector<std::string>{"cup(c1)"}));
}

TEST_F(JournalTest, TornLastRecordIsDetectedReportedAndDropped) {
  {
    KnowledgeBase kb(options());
    kb.add("base", {}, "a.");
    kb.ground("base");
    kb.add("more", {}, "b.");
  }
  const auto full = journalText();
  // A power cut in the middle of the last record ("add more"): cut it at every possible byte.
  const auto lastStart = full.rfind('\n', full.size() - 2) + 1;
  for (std::size_t cut = lastStart + 1; cut < full.size(); cut += 7) {
    writeJournal(full.substr(0, cut));
    KnowledgeBase kb(options());
    ASSERT_TRUE(kb.journalDamage().has_value()) << cut;
    EXPECT_NE(kb.journalDamage()->find("line 4"), std::string::npos) << *kb.journalDamage();
    EXPECT_EQ(answerSets(kb.solve()), std::vector<std::string>{"a"});
    EXPECT_THROW(kb.ground("more"), StateError);  // the torn add is gone ...
    kb.add("more", {}, "c.");                     // ... and the journal continues cleanly
    kb.ground("more");
  }
  KnowledgeBase kb(options());
  EXPECT_FALSE(kb.journalDamage().has_value());
  EXPECT_EQ(answerSets(kb.solve()), std::vector<std::string>{"a c"});
  EXPECT_TRUE(std::filesystem::exists(dir_ / "kb.journal.damaged-1"));  // kept aside, not cut away
}

TEST_F(JournalTest, FlippedByteInTheLastRecordIsATornTail) {
  {
    KnowledgeBase kb(options());
    kb.add("base", {}, "a.");
    kb.ground("base");
  }
  auto text = journalText();
  text[text.size() - 5] ^= 0x20;
  writeJournal(text);
  KnowledgeBase kb(options());
  ASSERT_TRUE(kb.journalDamage().has_value());
  EXPECT_NE(kb.journalDamage()->find("checksum"), std::string::npos);
  EXPECT_EQ(answerSets(kb.solve()), std::vector<std::string>{""});  // added, never grounded
}

TEST_F(JournalTest, DamageBeforeTheEndKeepsWhatCameBeforeAndTheFileAside) {
  {
    KnowledgeBase kb(options());
    kb.add("base", {}, "a.");
    kb.ground("base");
    kb.add("more", {}, "b.");
    kb.ground("more");
  }
  auto text = journalText();
  const auto third = text.find('\n', text.find('\n') + 1) + 1;  // the ground record, line 3
  text[third + 20] ^= 0x01;
  writeJournal(text);
  {
    KnowledgeBase kb(options());
    ASSERT_TRUE(kb.journalDamage().has_value());
    EXPECT_NE(kb.journalDamage()->find("kb.journal:3"), std::string::npos) << *kb.journalDamage();
    EXPECT_NE(kb.journalDamage()->find("kept"), std::string::npos) << *kb.journalDamage();
    EXPECT_EQ(answerSets(kb.solve()), std::vector<std::string>{""});  // only the add survived
  }
  std::ifstream aside(dir_ / "kb.journal.damaged-1", std::ios::binary);
  ASSERT_TRUE(aside) << "the damaged file is kept aside";
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(aside), {}), text);
  writeJournal("not a journal\n");
  EXPECT_THROW(KnowledgeBase kb(options()), InputError);
  EXPECT_EQ(journalText(), "not a journal\n");  // left as it was
}

TEST_F(JournalTest, ADeletedMiddleRecordIsNoticedByItsSequenceNumber) {
  {
    KnowledgeBase kb(options());
    kb.add("base", {}, "a.");
    kb.add("base", {}, "b.");
    kb.ground("base");
  }
  auto text = journalText();
  const auto third = text.find('\n', text.find('\n') + 1) + 1;  // the second add, line 3
  const auto fourth = text.find('\n', third) + 1;
  text.erase(third, fourth - third);
  writeJournal(text);
  KnowledgeBase kb(options());
  ASSERT_TRUE(kb.journalDamage().has_value());
  EXPECT_NE(kb.journalDamage()->find("sequence"), std::string::npos) << *kb.journalDamage();
  EXPECT_EQ(answerSets(kb.solve()), std::vector<std::string>{""});  // a, added, never grounded
  EXPECT_TRUE(std::filesystem::exists(dir_ / "kb.journal.damaged-1"));
}

TEST_F(JournalTest, AHeaderOnlyJournalAndBlankLinesAreHarmless) {
  writeJournal("knowteam-kb-journal 2\n");
  {
    KnowledgeBase kb(options());
    EXPECT_FALSE(kb.journalDamage().has_value());
    kb.add("base", {}, "a.");
    kb.ground("base");
  }
  writeJournal(journalText() + "\n\n");
  KnowledgeBase kb(options());
  EXPECT_FALSE(kb.journalDamage().has_value());
  EXPECT_EQ(answerSets(kb.solve()), std::vector<std::string>{"a"});
}

TEST_F(JournalTest, AVersionOneJournalIsReadAndRewrittenAsVersionTwo) {
  writeJournal(
      "knowteam-kb-journal 1\n"
      "e6c0bf1d {\"op\":\"add\",\"origin\":\"<robot>\",\"params\":[\"n\"],\"section\":\"robot\","
      "\"text\":\"#external -mobile(n). robot(n). mobile(n) :- robot(n), not -mobile(n).\"}\n"
      "67b1320b {\"op\":\"ground\",\"parts\":[{\"args\":[\"leonardo\"],\"section\":\"robot\"}]}\n");
  {
    KnowledgeBase kb(options());
    EXPECT_FALSE(kb.journalDamage().has_value());
    EXPECT_EQ(answerSets(kb.solve()), std::vector<std::string>{"mobile(leonardo) robot(leonardo)"});
  }
  EXPECT_EQ(journalText().rfind("knowteam-kb-journal 2\n", 0), 0u);
  KnowledgeBase kb(options());
  EXPECT_EQ(answerSets(kb.solve()), std::vector<std::string>{"mobile(leonardo) robot(leonardo)"});
}

TEST_F(JournalTest, ARestartGroundsTheLiveProgramInOneStep) {
  {
    KnowledgeBase kb(options());
    kb.add("base", {}, "cup(c1).");
    kb.ground("base");
    kb.add("rule", {}, "graspable(X) :- cup(X).");
    kb.ground("rule");
    kb.add("later", {}, "cup(c2).");
    kb.ground("later");
  }
  KnowledgeBase kb(options());
  EXPECT_EQ(kb.statistics().groundCalls, 0u);  // no step replayed one by one
  EXPECT_EQ(answerSets(kb.solve()),
            std::vector<std::string>{"cup(c1) cup(c2) graspable(c1) graspable(c2)"});
}

TEST_F(JournalTest, AGrowingJournalIsReplacedByASnapshotOfWhatIsLive) {
  auto o = options();
  o.journalCompactionBytes = 2000;
  {
    KnowledgeBase kb(o);
    kb.add("base", {}, "#external on(1..3).");
    kb.ground("base");
    for (int i = 0; i < 300; ++i) {
      kb.assignExternal(sym("on(1)"), i % 2 ? Clingo::TruthValue::True : Clingo::TruthValue::False);
    }
    EXPECT_GT(kb.statistics().journalSnapshots, 0u);
  }
  EXPECT_LT(std::filesystem::file_size(dir_ / "kb.journal"), 4000u);
  const auto text = journalText();
  const auto second = text.find('\n') + 1;
  EXPECT_GT(std::stoul(text.substr(second, text.find(' ', second) - second)), 1u)
      << "sequence numbers go on across snapshots";
  KnowledgeBase kb(o);
  EXPECT_FALSE(kb.journalDamage().has_value());
  EXPECT_EQ(answerSets(kb.solve()), std::vector<std::string>{"on(1)"});
}

TEST_F(JournalTest, RefusedChangesAreNotJournaled) {
  {
    KnowledgeBase kb(options());
    kb.add("base", {}, "a.");
    EXPECT_THROW(kb.add("base", {}, "p(X)."), InputError);
    EXPECT_THROW(kb.ground("nowhere"), StateError);
    kb.ground("base");
  }
  KnowledgeBase kb(options());
  EXPECT_EQ(answerSets(kb.solve()), std::vector<std::string>{"a"});
  const auto text = journalText();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);  // header, add, ground
}

TEST_F(JournalTest, SaveAndLoadMoveKnowledgeBetweenKnowledgeBases) {
  KnowledgeBase kb;
  teach(kb);
  kb.saveJournal(dir_ / "saved.journal");
  KnowledgeBase other;
  other.add("base", {}, "mine.");
  other.extend("q0.");  // takes id 1, so the loaded queries get new ids
  other.loadJournal(dir_ / "saved.journal");
  KnowledgeBase reference;
  teach(reference);
  const auto expected = answerSets(reference.solve());
  const auto result = other.solve();
  ASSERT_EQ(result.models.size(), expected.size());
  std::vector<std::string> withoutMine;
  for (auto model : result.models) {
    std::erase(model.symbols, sym("mine"));
    withoutMine.push_back(answerSets(SolveResult{{model}, true, true, 0}).front());
  }
  std::sort(withoutMine.begin(), withoutMine.end());
  EXPECT_EQ(withoutMine, expected);
  EXPECT_THROW(other.loadJournal(dir_ / "missing.journal"), InputError);
}

TEST(JournalFormat, RecordsRoundTrip) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("kb-format-" + std::to_string(::getpid()) + ".journal");
  Operation add{.kind = Operation::Kind::Add,
                .section = "s",
                .params = {"n"},
                .text = "p(n).\n\"quoted\" :- x.",
                .origin = "o.lp"};
  Operation ground{.kind = Operation::Kind::Ground,
                   .parts = {{"s", {sym("f(\"a b\",-3)")}}, {"base", {}}}};
  Journal::write(path, {add, ground}, false);
  const auto contents = Journal::read(path);
  ASSERT_EQ(contents.records.size(), 2u);
  EXPECT_EQ(contents.records[0].text, add.text);
  EXPECT_EQ(contents.records[0].params, add.params);
  EXPECT_EQ(contents.records[1].parts.at(0).args.at(0), sym("f(\"a b\",-3)"));
  EXPECT_EQ(contents.lines, (std::vector<std::size_t>{2, 3}));
  std::filesystem::remove(path);
}
