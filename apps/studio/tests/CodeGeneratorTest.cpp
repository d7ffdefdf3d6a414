#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "knowteam/engine/io/PlanLoader.hpp"
#include "knowteam/studio/CodeGenerator.hpp"

namespace knowteam::studio {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& f) {
  std::ifstream in(f);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::unique_ptr<engine::model::Model> model(const std::string& behaviourName, bool withSecond) {
  std::vector<engine::io::PlanText> texts = {
      {"tasks.tsk",
       R"({"id": 1, "name": "tasks", "tasks": [{"id": 2, "name": "Go", "taskRepository": 1}]})"},
      {"Move.beh", R"({"id": 20, "name": ")" + behaviourName + R"(", "frequency": 10})"},
      {"Main.pml", R"({"id": 100, "name": "Main", "masterPlan": true,
        "entryPoints": [{"id": 101, "task": 2, "state": 110, "plan": 100}],
        "states": [{"id": 110, "name": "Moving", "type": "State", "parentPlan": 100, "entryPoint": 101,
                    "confAbstractPlanWrappers": [{"id": 111, "abstractPlan": 20}],
                    "inTransitions": [], "outTransitions": []}],
        "transitions": []})"}};
  if (withSecond) {
    texts.push_back({"Look.beh", R"({"id": 30, "name": "Look", "frequency": 5})"});
  }
  auto loaded = engine::io::PlanLoader().loadTexts(texts);
  EXPECT_TRUE(loaded.ok());
  for (const auto& d : loaded.diagnostics)
    ADD_FAILURE() << d.toString();
  return std::move(loaded.model);
}

class CodeGeneratorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() /
           ("studio-codegen-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(out_);
  }
  void TearDown() override { fs::remove_all(out_); }
  fs::path out_;
};

TEST_F(CodeGeneratorTest, GeneratesBasesUserFilesAndRegistration) {
  const auto report = CodeGenerator().generate(*model("Move", true), out_);
  EXPECT_EQ(report.behaviours, 2u);
  EXPECT_EQ(report.utilities, 1u);
  EXPECT_TRUE(fs::exists(out_ / "generated/behaviours/MoveBase.hpp"));
  EXPECT_TRUE(fs::exists(out_ / "user/behaviours/Move.cpp"));
  EXPECT_TRUE(fs::exists(out_ / "user/utilities/MainUtility.cpp"));
  const std::string reg = read(out_ / "generated/Registration.cpp");
  EXPECT_NE(reg.find(R"(registry.addBehaviour("Move", [] { return std::make_unique<Move>(); });)"),
            std::string::npos);
  EXPECT_NE(reg.find(R"(registry.addUtility("Main")"), std::string::npos);
}

TEST_F(CodeGeneratorTest, HandWrittenCodeSurvivesRegeneration) {
  CodeGenerator().generate(*model("Move", false), out_);
  const fs::path user = out_ / "user/behaviours/Move.cpp";
  std::ofstream(user, std::ios::app) << "// my own code\n";
  const auto report = CodeGenerator().generate(*model("Move", false), out_);
  EXPECT_TRUE(report.created.empty());
  EXPECT_NE(read(user).find("// my own code"), std::string::npos);
}

TEST_F(CodeGeneratorTest, RenamingAnElementTakesItsUserCodeAlong) {
  CodeGenerator().generate(*model("Move", false), out_);
  std::ofstream(out_ / "user/behaviours/Move.cpp", std::ios::app) << "// Move's own code\n";
  const auto report = CodeGenerator().generate(*model("Drive", false), out_);
  ASSERT_EQ(report.renamed.size(), 2u);
  EXPECT_FALSE(fs::exists(out_ / "user/behaviours/Move.cpp"));
  EXPECT_FALSE(fs::exists(out_ / "generated/behaviours/MoveBase.hpp"));
  const std::string source = read(out_ / "user/behaviours/Drive.cpp");
  EXPECT_NE(source.find("void Drive::run("), std::string::npos);
  EXPECT_NE(source.find("// Drive's own code"), std::string::npos);  // whole words follow the name
  EXPECT_NE(read(out_ / "user/behaviours/Drive.hpp").find("public DriveBase"), std::string::npos);
}

TEST_F(CodeGeneratorTest, DeletingAnElementRetiresItsUserCode) {
  CodeGenerator().generate(*model("Move", true), out_);
  const auto report = CodeGenerator().generate(*model("Move", false), out_);
  EXPECT_EQ(report.retired.size(), 2u);
  EXPECT_TRUE(fs::exists(out_ / "user/retired/behaviours/Look.cpp"));
  EXPECT_FALSE(fs::exists(out_ / "generated/behaviours/LookBase.hpp"));
  EXPECT_EQ(read(out_ / "generated/Registration.cpp").find("Look"), std::string::npos);
}

TEST_F(CodeGeneratorTest, StandardLibraryElementsAreLeftOut) {
  std::vector<engine::io::PlanText> texts = {{"RunFor.beh", R"({"id": 20, "name": "RunFor"})"}};
  auto loaded = engine::io::PlanLoader().loadTexts(texts);
  ASSERT_TRUE(loaded.ok());
  EXPECT_EQ(CodeGenerator().generate(*loaded.model, out_).behaviours, 0u);
  EXPECT_EQ(CodeGenerator({true, "generated"}).generate(*loaded.model, out_).behaviours, 1u);
}

}  // namespace
}  // namespace knowteam::studio

namespace knowteam::studio {
namespace {

// One condition per formalism (tests/data/formalisms): C++ over a variable, CSP text, ASP.
TEST(CodeGeneratorFormalisms, GeneratesConstraintCodePerFormalism) {
  auto loaded = engine::io::PlanLoader().load({KNOWTEAM_FORMALISMS_PLANS});
  ASSERT_TRUE(loaded.ok());
  const auto out = fs::temp_directory_path() / "studio-codegen-formalisms";
  fs::remove_all(out);
  const auto report = CodeGenerator().generate(*loaded.model, out);
  EXPECT_EQ(report.constraints, 1u);
  EXPECT_TRUE(fs::exists(out / "user/constraints/ReachableConstraint.cpp"));
  EXPECT_TRUE(fs::exists(out / "user/conditions/NearCondition.cpp"));      // CSP: evaluated in C++
  EXPECT_FALSE(fs::exists(out / "user/conditions/CupSeenCondition.cpp"));  // ASP: AspCondition
  const auto registration = read(out / "generated/Registration.cpp");
  EXPECT_NE(registration.find("registry.addConstraint(\"Reachable\""), std::string::npos);
  const auto formalisms = read(out / "generated/Formalisms.cpp");
  EXPECT_NE(formalisms.find("{511LL, \"CSP\", R\"KT(X in [0, 10]"), std::string::npos);
  EXPECT_NE(formalisms.find("{540LL, \"ASP\", R\"KT(cupSeen(C), not broken(C))KT\"}"),
            std::string::npos);
  EXPECT_NE(formalisms.find("registerAspConditions(registry, model, *kb)"), std::string::npos);
  EXPECT_NE(formalisms.find("CspEngineSolver"), std::string::npos);
  EXPECT_NE(read(out / "sources.cmake").find("generated/Formalisms.cpp"), std::string::npos);
  fs::remove_all(out);
}

}  // namespace
}  // namespace knowteam::studio
