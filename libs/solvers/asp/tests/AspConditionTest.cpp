#include <gtest/gtest.h>

#include "KbState.hpp"
#include "TransportWorld.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/engine/model/ModelBuilder.hpp"
#include "knowteam/solvers/asp/AspCondition.hpp"

using namespace knowteam;
using namespace knowteam::solvers::asp;
using namespace knowteam::solvers::asp::testing;

namespace {

struct AspConditionTest : ::testing::Test {
  AspConditionTest() { loadTransportWorld(kb); }
  kb::KnowledgeBase kb;
};

std::unique_ptr<engine::model::Model> modelWith(std::vector<engine::model::Condition> conditions) {
  engine::model::ModelBuilder builder;
  auto repository = std::make_unique<engine::model::ConditionRepository>();
  repository->id = 1;
  repository->name = "conditions";
  repository->file = "conditions.cnd";
  repository->conditions = std::move(conditions);
  builder.add(std::move(repository));
  return builder.finish();
}

engine::model::Condition condition(engine::model::ElementId id, const std::string& name,
                                   const std::string& text, const std::string& plugin = "ASP") {
  engine::model::Condition c;
  c.id = id;
  c.name = name;
  c.file = "conditions.cnd";
  c.role = engine::model::ConditionRole::Transition;
  c.conditionString = text;
  c.pluginName = plugin;
  return c;
}

}  // namespace

TEST_F(AspConditionTest, HoldsIffTheQueryMatchesAfterTheLatestSolve) {
  AspCondition handle(kb, "object(X), hasHandle(X), weight(X,W), W > 5", "HeavyWithHandle");
  EXPECT_FALSE(handle.holds());  // nothing solved since it was registered
  kb.solve();
  EXPECT_TRUE(handle.holds());  // box
  setHandle(kb, "box", false);
  kb.solve();
  EXPECT_FALSE(handle.holds());
  setHandle(kb, "box", true);
  kb.solve();
  EXPECT_TRUE(handle.holds());
}

// The condition's rule is grounded when it is registered (the module property, thesis §7.3):
// facts added afterwards reach it only through externals it already saw; a condition registered
// after them sees them.
TEST_F(AspConditionTest, SeesFactsGroundedBeforeAndAfterIt) {
  // The knowledge base means its live program grounded in one step: a condition made before a
  // fact was learnt sees it as one made afterwards does.
  AspCondition early(kb, "weight(vase,W), W > 5", "Early");
  kb.add("learnt", {}, "weight(vase,7).", "teach.lp");
  kb.ground("learnt");
  AspCondition late(kb, "weight(vase,W), W > 5", "Late");
  kb.solve();
  EXPECT_TRUE(early.holds());
  EXPECT_TRUE(late.holds());
}

TEST_F(AspConditionTest, OptimisationLinesAreNoPartOfTheCondition) {
  AspCondition light(kb, "hasHandle(X)\n#minimize { W,X : weight(X,W) }.", "Light");
  kb.solve();
  EXPECT_TRUE(light.holds());
}

TEST_F(AspConditionTest, LeavesTheKnowledgeBaseWhenDestroyed) {
  kb.solve();
  const auto before = stateOf(kb);
  {
    AspCondition handle(kb, "hasHandle(cup)", "CupHasHandle");
    EXPECT_EQ(kb.statistics().extensionQueries, 1u);
  }
  EXPECT_EQ(kb.statistics().extensionQueries, 0u);
  EXPECT_EQ(modelsOf(kb.solve()), before.models);
}

TEST_F(AspConditionTest, BadBodyNamesItsOriginAndChangesNothing) {
  kb.solve();
  const auto before = stateOf(kb);
  try {
    AspCondition broken(kb, "hasHandle(X", "condition 'Broken' (9)");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("condition 'Broken' (9)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(AspCondition(kb, "not hasHandle(X)", "unsafe"), InputError);
  EXPECT_THROW(AspCondition(kb, "hasHandle(cup). hasHandle(book)", "two rules"), InputError);
  EXPECT_EQ(stateOf(kb), before);
}

TEST_F(AspConditionTest, RegistryBindsEveryAspConditionOfTheModel) {
  const auto model = modelWith({condition(21, "CupHasHandle", "hasHandle(cup)"),
                                condition(22, "BookHasHandle", "hasHandle(book)"),
                                condition(23, "Near", "x - 2", "CSP")});
  auto registry = engine::ImplementationRegistry::withStandardLibrary();
  registerAspConditions(registry, *model, kb);
  const auto* cup = registry.findCondition({"CupHasHandle", "21"});
  const auto* book = registry.findCondition({"BookHasHandle", "22"});
  ASSERT_NE(cup, nullptr);
  ASSERT_NE(book, nullptr);
  EXPECT_EQ(registry.findCondition({"Near", "23"}), nullptr);
  auto cupCondition = (*cup)();
  auto bookCondition = (*book)();
  kb.solve();
  EXPECT_TRUE(dynamic_cast<AspCondition&>(*cupCondition).holds());
  EXPECT_FALSE(dynamic_cast<AspCondition&>(*bookCondition).holds());
}

TEST_F(AspConditionTest, RegistryRefusesABadBodyNamingTheCondition) {
  const auto model = modelWith(
      {condition(21, "CupHasHandle", "hasHandle(cup)"), condition(24, "Broken", "hasHandle(")});
  auto registry = engine::ImplementationRegistry::withStandardLibrary();
  const auto names = registry.conditionNames();
  try {
    registerAspConditions(registry, *model, kb);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("conditions.cnd"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("24"), std::string::npos) << e.what();
  }
  EXPECT_EQ(registry.conditionNames(), names);
  EXPECT_EQ(kb.statistics().extensionQueries, 0u);
}
