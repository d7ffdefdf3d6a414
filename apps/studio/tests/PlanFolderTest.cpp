#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "knowteam/core/Error.hpp"
#include "knowteam/studio/PlanFolder.hpp"

namespace knowteam::studio {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class PlanFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("studio-folder-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::copy(fs::path(KNOWTEAM_SOURCE_DIR) / "examples/plans/coffee", dir_,
             fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string read(const fs::path& f) {
    std::ifstream in(f);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  fs::path dir_;
};

TEST_F(PlanFolderTest, TreeListsEveryPlanFileWithItsElements) {
  const json tree = PlanFolder(dir_).tree();
  ASSERT_EQ(tree["files"].size(), 5u);
  EXPECT_EQ(tree["files"][0]["path"], "Coffee.pml");
  EXPECT_EQ(tree["files"][0]["kind"], "plan");
  const auto& tasks = tree["files"][4];
  EXPECT_EQ(tasks["path"], "tasks.tsk");
  ASSERT_EQ(tasks["elements"].size(), 2u);
  EXPECT_EQ(tasks["elements"][0]["name"], "Serve");
}

TEST_F(PlanFolderTest, WhereUsedFindsEntryPointsThatNameATask) {
  const auto uses = PlanFolder(dir_).whereUsed(2);
  ASSERT_EQ(uses.size(), 1u);
  EXPECT_EQ(uses[0].file, "Coffee.pml");
  EXPECT_EQ(uses[0].pointer, "/entryPoints/0/task");
  EXPECT_EQ(uses[0].holder, 101);
}

TEST_F(PlanFolderTest, DeletingAUsedFileIsRefusedWithThePlaces) {
  PlanFolder folder(dir_);
  const auto uses = folder.remove("RunFor.beh");
  ASSERT_EQ(uses.size(), 2u);
  EXPECT_EQ(uses[0].file, "Coffee.pml");
  EXPECT_EQ(uses[1].file, "Deliver.pml");
  EXPECT_TRUE(fs::exists(dir_ / "RunFor.beh"));
}

TEST_F(PlanFolderTest, DeletingAnUnusedFileRemovesItAndItsLayout) {
  std::ofstream(dir_ / "Spare.pml")
      << R"({"id": 900, "name": "Spare", "entryPoints": [], "states": [], "transitions": []})";
  std::ofstream(dir_ / "Spare.pmlex") << "{}";
  EXPECT_TRUE(PlanFolder(dir_).remove("Spare.pml").empty());
  EXPECT_FALSE(fs::exists(dir_ / "Spare.pml"));
  EXPECT_FALSE(fs::exists(dir_ / "Spare.pmlex"));
}

TEST_F(PlanFolderTest, SavingAValidPlanWritesTheCanonicalShapeAndItsLayout) {
  PlanFolder folder(dir_);
  const json plan = {
      {"id", 300},
      {"name", "Wait"},
      {"entryPoints", {{{"id", 301}, {"task", 2}, {"state", 310}, {"plan", 300}}}},
      {"states",
       {{{"id", 310},
         {"name", "Waiting"},
         {"type", "State"},
         {"parentPlan", 300},
         {"entryPoint", 301},
         {"inTransitions", json::array()},
         {"outTransitions", {320}}},
        {{"id", 311},
         {"name", "Done"},
         {"type", "TerminalState"},
         {"success", true},
         {"parentPlan", 300},
         {"inTransitions", {320}},
         {"outTransitions", json::array()}}}},
      {"transitions", {{{"id", 320}, {"inState", 310}, {"outState", 311}, {"condition", 11}}}}};
  const auto outcome =
      folder.save("Wait.pml", plan, {{"positions", {{"310", {{"x", 10}, {"y", 20}}}}}});
  EXPECT_TRUE(outcome.canonical);
  for (const auto& d : outcome.diagnostics)
    EXPECT_FALSE(d.isError()) << d.toString();
  const json saved = json::parse(read(dir_ / "Wait.pml"));
  EXPECT_EQ(saved["states"][1]["success"], true);
  EXPECT_TRUE(saved.contains("masterPlan"));  // canonical: every field, defaults included
  EXPECT_EQ(folder.layout("Wait.pml")["positions"]["310"]["x"], 10);
  EXPECT_TRUE(folder.validate().empty() || !folder.validate()[0].isError());
}

TEST_F(PlanFolderTest, ABrokenReferenceIsSavedAsGivenAndReported) {
  PlanFolder folder(dir_);
  json plan = json::parse(read(dir_ / "Deliver.pml"));
  plan["entryPoints"][0]["task"] = 4242;
  const auto outcome = folder.save("Deliver.pml", plan, nullptr);
  EXPECT_FALSE(outcome.canonical);
  bool found = false;
  for (const auto& d : outcome.diagnostics) {
    if (d.isError() && d.element == 201 && d.reason.find("4242") != std::string::npos)
      found = true;
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(json::parse(read(dir_ / "Deliver.pml"))["entryPoints"][0]["task"], 4242);
}

TEST_F(PlanFolderTest, ADraftIsValidatedWithoutBeingWritten) {
  PlanFolder folder(dir_);
  const std::string before = read(dir_ / "Deliver.pml");
  const auto diagnostics =
      folder.validate(std::make_pair(std::string("Deliver.pml"), std::string("{ not json")));
  const auto syntax = std::find_if(diagnostics.begin(), diagnostics.end(),
                                   [](const auto& d) { return d.file == "Deliver.pml"; });
  ASSERT_NE(syntax, diagnostics.end());
  EXPECT_GT(syntax->line, 0u);
  EXPECT_EQ(read(dir_ / "Deliver.pml"), before);
}

TEST_F(PlanFolderTest, PathsOutsideTheFolderAreRefused) {
  PlanFolder folder(dir_);
  EXPECT_THROW(folder.read("../etc/passwd"), InputError);
  EXPECT_THROW(folder.read("/etc/passwd"), InputError);
  EXPECT_THROW(folder.save("../x.pml", json{{"id", 1}}, nullptr), InputError);
  EXPECT_THROW(folder.save("notes.txt", json{{"id", 1}}, nullptr), InputError);
  EXPECT_THROW(folder.remove("Nope.pml"), InputError);
}

}  // namespace
}  // namespace knowteam::studio
