// The update cycle of a knowledge base (set externals, solve, read the model) and how it reads
// models: assignAndSolve, and models larger than the reading buffer.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "TestSupport.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

using namespace knowteam;
using namespace knowteam::kb;
using knowteam::kb::test::answerSets;
using knowteam::kb::test::sym;

namespace {

constexpr auto kTrue = Clingo::TruthValue::True;
constexpr auto kFalse = Clingo::TruthValue::False;

constexpr const char* kAlarm =
    "#external alarm. #external door(1..2). siren :- alarm. "
    "open(X) :- door(X).";

// The shown symbols of every model of `program`, read with clingo.hh's own Model::symbols.
std::vector<std::string> clingoAnswerSets(const std::string& program) {
  char const* allModels[] = {"--models=0"};
  Clingo::Control control(Clingo::StringSpan{allModels, 1});
  control.add("base", {}, program.c_str());
  control.ground({{"base", {}}});
  SolveResult result;
  auto handle = control.solve();
  for (const auto& m : handle) {
    result.models.push_back(Model{m.symbols(Clingo::ShowType::Shown), {}, true, 0});
  }
  return answerSets(result);
}

}  // namespace

TEST(KnowledgeBaseUpdateCycle, AssignAndSolveIsAssignExternalsThenSolve) {
  KnowledgeBase one;
  KnowledgeBaseOptions blocking;
  blocking.handOffSpin = std::chrono::microseconds(0);  // every hand-off blocks
  KnowledgeBase two(blocking);
  for (auto* kb : {&one, &two}) {
    kb->add("base", {}, kAlarm);
    kb->ground("base");
  }
  const std::vector<std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>>> cycles = {
      {{sym("alarm"), kTrue}},
      {{sym("door(1)"), kTrue}, {sym("door(2)"), kTrue}},
      {{sym("alarm"), kFalse}, {sym("door(1)"), Clingo::TruthValue::Free}},
      {},
  };
  for (const auto& cycle : cycles) {
    const auto combined = one.assignAndSolve(cycle);
    two.assignExternals(cycle);
    const auto separate = two.solve();
    EXPECT_EQ(answerSets(combined), answerSets(separate));
    EXPECT_EQ(combined.solveNumber, separate.solveNumber);
    EXPECT_EQ(answerSets(one.snapshot()->result()), answerSets(combined));
  }
  // door(1) is free: two models, one with open(1) and one without; the model limit applies.
  EXPECT_EQ(one.assignAndSolve({}, 0).models.size(), 2u);
  EXPECT_EQ(one.assignAndSolve({}, 1).models.size(), 1u);
  SolveOptions options;
  options.assumptions = {{sym("door(1)"), true}};
  EXPECT_EQ(answerSets(one.assignAndSolve({{sym("alarm"), kTrue}}, options)),
            (std::vector<std::string>{"alarm door(1) door(2) open(1) open(2) siren"}));
}

TEST(KnowledgeBaseUpdateCycle, AssignAndSolveWithABadAtomChangesNothing) {
  KnowledgeBase kb;
  kb.add("base", {}, kAlarm);
  kb.ground("base");
  const auto before = kb.assignAndSolve({{sym("door(1)"), kTrue}});
  EXPECT_THROW(kb.assignAndSolve({{sym("alarm"), kTrue}, {sym("door(3)"), kTrue}}), StateError);
  EXPECT_THROW(kb.assignAndSolve({{sym("siren"), kTrue}}), StateError);  // not an external
  // Neither alarm was assigned nor a solve done.
  EXPECT_EQ(kb.snapshot()->result().solveNumber, before.solveNumber);
  const auto after = kb.solve();
  EXPECT_EQ(answerSets(after), answerSets(before));
  EXPECT_EQ(after.solveNumber, before.solveNumber + 1);
}

TEST(KnowledgeBaseUpdateCycle, AssignAndSolveIsJournalled) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("knowteam-kb-update-cycle-" + std::to_string(::getpid()) + ".journal");
  std::filesystem::remove(path);
  std::vector<std::string> models;
  {
    KnowledgeBaseOptions options;
    options.journal = path;
    options.syncJournal = false;
    KnowledgeBase kb(options);
    kb.add("base", {}, kAlarm);
    kb.ground("base");
    kb.assignAndSolve({{sym("alarm"), kTrue}, {sym("door(2)"), kTrue}});
    models = answerSets(kb.assignAndSolve({{sym("door(2)"), kFalse}, {sym("door(1)"), kTrue}}));
  }
  KnowledgeBaseOptions options;
  options.journal = path;
  options.syncJournal = false;
  KnowledgeBase replayed(options);
  EXPECT_EQ(answerSets(replayed.solve()), models);
  EXPECT_EQ(models, (std::vector<std::string>{"alarm door(1) open(1) siren"}));
  std::filesystem::remove(path);
}

// Models are read into a buffer sized by the models seen so far; one that outgrows it, shown
// terms of every kind (including #sup and #inf, which sort last and first) and an empty model
// must all come out exactly as clingo's own Model::symbols gives them.
TEST(KnowledgeBaseUpdateCycle, ModelsOfAnySizeAreReadCompletely) {
  KnowledgeBase kb;
  kb.add("base", {}, "#external big. small(1..3).");
  kb.add("grow", {}, "p(1..20000) :- big.");
  kb.ground("base");
  EXPECT_EQ(kb.solve().models.at(0).symbols.size(), 3u);
  kb.ground("grow");
  kb.assignExternal(sym("big"), kTrue);
  EXPECT_EQ(kb.solve().models.at(0).symbols.size(), 20004u);  // small/1, big, p/1
  EXPECT_EQ(kb.filter(FilterQuery::parse("p(20000)")).inAll.size(), 1u);
  kb.assignExternal(sym("big"), kFalse);
  EXPECT_EQ(kb.solve().models.at(0).symbols.size(), 3u);
  kb.assignExternal(sym("big"), kTrue);
  EXPECT_EQ(kb.solve().models.at(0).symbols.size(), 20004u);

  const std::string shown =
      "{ a; b }. #show. #show x : a. #show (1,2) : b. #show \"text\". #show #inf. #show #sup : a.";
  KnowledgeBase terms;
  terms.add("base", {}, shown);
  terms.ground("base");
  const auto result = terms.solve();
  EXPECT_EQ(answerSets(result), clingoAnswerSets(shown));
  EXPECT_EQ(answerSets(result).size(), 4u);

  KnowledgeBase empty;
  empty.add("base", {}, "#show.");
  empty.ground("base");
  const auto none = empty.solve();
  ASSERT_EQ(none.models.size(), 1u);
  EXPECT_TRUE(none.models[0].symbols.empty());
}
