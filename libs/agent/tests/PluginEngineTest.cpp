// The good fixture plugin's code in a real engine on simulated time, its knowledge-base behaviour
// against the executable's kb symbols, and the implementations the plans need and nobody provides.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "knowteam/agent/PluginLoader.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"
#include "knowteam/engine/model/Behaviour.hpp"
#include "knowteam/engine/runtime/Engine.hpp"

namespace knowteam::agent {
namespace {

using namespace std::chrono_literals;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::SizeIs;
namespace fs = std::filesystem;

const fs::path kGood = KNOWTEAM_FIXTURE_GOOD;
const fs::path kOtherVersion = KNOWTEAM_FIXTURE_OTHER_VERSION;

class PluginEngineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto loaded = engine::io::PlanLoader().load({KNOWTEAM_FIXTURE_PLANS});
    ASSERT_TRUE(loaded.ok()) << (loaded.diagnostics.empty() ? ""
                                                            : loaded.diagnostics[0].toString());
    model = std::move(loaded.model);
    options.masterPlan = "Mark";
  }
  bool logged(engine::Rule rule, const std::string& text) const {
    for (const auto& a : engine->ruleLog().entries()) {
      if (a.rule == rule && a.detail.find(text) != std::string::npos) {
        return true;
      }
    }
    return false;
  }

  std::unique_ptr<engine::model::Model> model;
  engine::EngineOptions options;
  engine::ImplementationRegistry registry = engine::ImplementationRegistry::withStandardLibrary();
  PluginRegistrar registrar{registry};
  // Declared before the engine: the plugins outlive what is made of their code.
  PluginLoader loader;
  SimulatedClock clock;
  std::unique_ptr<engine::Engine> engine;
};

TEST_F(PluginEngineTest, AGoodPluginsBehaviourRunsInAnEngineStep) {
  ASSERT_THAT(loader.load({kGood}, registrar), IsEmpty());
  engine = std::make_unique<engine::Engine>(*model, registry, clock, options);
  for (int i = 0; i < 5 && !logged(engine::Rule::Trans, "Write -> Done"); ++i) {
    engine->step();
    clock.advance(100ms);
  }
  EXPECT_EQ(engine->world().get("mark"), nlohmann::json("from the plan"));
  EXPECT_TRUE(logged(engine::Rule::Trans, "Write -> Done"));
}

TEST_F(PluginEngineTest, APluginsKnowledgeBaseBehaviourUsesTheExecutablesKnowledgeBase) {
  ASSERT_THAT(loader.load({kGood}, registrar), IsEmpty());
  auto behaviour = (*registry.findBehaviour({"CountModels"}))();
  engine::model::Behaviour element;
  element.name = "CountModels";
  engine::Blackboard world;
  engine::BehaviourContext context(element, {{"program", "a. {b}."}},
                                   std::make_shared<engine::Blackboard>(), world, clock);
  behaviour->run(context);
  EXPECT_EQ(context.outcome(), 1);
  EXPECT_EQ(world.get("models"), nlohmann::json(2));
}

TEST_F(PluginEngineTest, MissingImplementationsNameEveryElementNobodyProvides) {
  const auto missing = missingImplementations(*model, registry, options);
  ASSERT_THAT(missing, SizeIs(2));
  EXPECT_THAT(missing,
              ::testing::Contains(HasSubstr("nobody implements behaviour 'WriteMark' (20")));
  EXPECT_THAT(missing, ::testing::Contains(HasSubstr("condition 'MarkWritten' (31")));
  ASSERT_THAT(loader.load({kGood}, registrar), IsEmpty());
  EXPECT_THAT(missingImplementations(*model, registry, options), IsEmpty());
}

TEST_F(PluginEngineTest, PluginProblemsAndMissingImplementationsAreReportedTogether) {
  auto problems = loader.load({kOtherVersion}, registrar);
  for (auto& m : missingImplementations(*model, registry, options)) {
    problems.push_back(std::move(m));
  }
  const PluginError error(problems, {kOtherVersion});
  EXPECT_THAT(error.problems(), SizeIs(3));
  EXPECT_THAT(
      std::string(error.what()),
      AllOf(HasSubstr("3 problem(s)"), HasSubstr(kOtherVersion.string() + ": built against"),
            HasSubstr("nobody implements behaviour 'WriteMark'"),
            HasSubstr("plugins given (none was kept):\n  " + kOtherVersion.string())));
}

TEST_F(PluginEngineTest, AnUnknownMasterPlanIsTheEnginesInputError) {
  options.masterPlan = "NoSuchPlan";
  EXPECT_THROW(missingImplementations(*model, registry, options), InputError);
}

}  // namespace
}  // namespace knowteam::agent
