// A broken copy of each kind of plan file yields the right error: file, element id and reason.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "knowteam/engine/io/CanonicalWriter.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"

namespace knowteam::engine {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::string kCompat = std::string(KNOWTEAM_SHARED_DIR) + "/alica-compat";
const std::string k2020 = kCompat + "/service-robot-ai";
const std::string k2023 = kCompat + "/rapyuta-alica-tests/alica_tests/etc";

std::vector<io::PlanText> readAll(const std::string& root) {
  std::vector<io::PlanText> out;
  for (const auto& f : io::PlanLoader::findFiles({root})) {
    std::ifstream in(f);
    std::ostringstream text;
    text << in.rdbuf();
    out.push_back({f.string(), text.str()});
  }
  return out;
}

// Loads every file of `root` with the one ending in `file` changed by `edit`; expects an error
// in that file (or `errorFile`), naming `element` (0: any), whose reason contains `reason`.
void expectError(const std::string& root, const std::string& file,
                 const std::function<void(json&)>& edit, const std::string& reason,
                 std::optional<model::ElementId> element = std::nullopt,
                 const std::string& errorFile = {}) {
  auto texts = readAll(root);
  bool edited = false;
  for (auto& t : texts) {
    if (t.name.ends_with("/" + file)) {
      json j = json::parse(t.text);
      edit(j);
      t.text = j.dump(2);
      edited = true;
    }
  }
  ASSERT_TRUE(edited) << file;
  const auto result = io::PlanLoader().loadTexts(texts);
  EXPECT_FALSE(result.ok());
  std::string all;
  for (const auto& d : result.diagnostics) {
    all += d.toString() + "\n";
    if (d.isError() && d.file.ends_with("/" + (errorFile.empty() ? file : errorFile)) &&
        d.reason.find(reason) != std::string::npos && (!element || d.element == element)) {
      return;
    }
  }
  ADD_FAILURE() << "no error '" << reason << "' in " << file << "; got:\n" << all;
}

TEST(BrokenFiles, EntryPointWithoutTask) {
  expectError(
      k2020, "Serve.pml", [](json& j) { j["entryPoints"][0].erase("task"); }, "has no task",
      1568825285315);
}

TEST(BrokenFiles, MinCardinalityAboveMax) {
  expectError(
      k2020, "Serve.pml",
      [](json& j) {
        j["entryPoints"][0]["minCardinality"] = 5;
        j["entryPoints"][0]["maxCardinality"] = 2;
      },
      "minCardinality 5 > maxCardinality 2", 1568825285315);
}

TEST(BrokenFiles, DanglingReference) {
  expectError(
      k2020, "Serve.pml",
      [](json& j) {
        j["states"][1]["confAbstractPlanWrappers"][0]["abstractPlan"] = "Behaviours/Nope.beh#42";
      },
      "dangling reference", 1596753066312);
}

TEST(BrokenFiles, WrongTypedReference) {
  // The task of an entry point names a behaviour.
  expectError(
      k2020, "Serve.pml", [](json& j) { j["entryPoints"][0]["task"] = "Move.beh#1568825137528"; },
      "should name a task, but 1568825137528 is the behaviour 'Move'", 1568825285315);
}

TEST(BrokenFiles, ReferenceNamingTheWrongFile) {
  expectError(
      k2020, "Serve.pml",
      [](json& j) {
        j["states"][1]["confAbstractPlanWrappers"][0]["abstractPlan"] =
            "Behaviours/Stop.beh#1568825137528";
      },
      "names file Stop.beh");
}

TEST(BrokenFiles, DuplicateIds) {
  expectError(
      k2020, "Serve.pml", [](json& j) { j["states"][1]["id"] = 1573418869596; },
      "duplicate id: plan 'Transport' has the id of 'MoveToPosition'", 1573418869596,
      "Transport.pml");
}

TEST(BrokenFiles, UnreachableState) {
  expectError(
      k2020, "Serve.pml",
      [](json& j) {
        j["states"].push_back(
            {{"type", "State"}, {"id", 77}, {"name", "Island"}, {"parentPlan", 1568825275605}});
      },
      "'Island' of plan 'Serve' is unreachable", 77);
}

TEST(BrokenFiles, TransitionAcrossPlans) {
  // Serve's transition now ends in a state of Transport.
  expectError(
      k2020, "Serve.pml", [](json& j) { j["transitions"][0]["outState"] = 1573418936395; },
      "crosses plans", 1568825336792);
}

TEST(BrokenFiles, PlanContainingItself) {
  expectError(
      k2020, "Serve.pml",
      [](json& j) {
        j["states"][1]["confAbstractPlanWrappers"][0]["abstractPlan"] = "Serve.pml#1568825275605";
      },
      "contains the plan itself");
}

TEST(BrokenFiles, CycleThroughPlans) {
  // Transport contains Serve, which contains Transport.
  expectError(
      k2020, "Transport.pml",
      [](json& j) {
        j["states"][0]["confAbstractPlanWrappers"][0]["abstractPlan"] = "Serve.pml#1568825275605";
      },
      "contains itself", std::nullopt, "Serve.pml");
}

TEST(BrokenFiles, InvalidJsonGivesLineAndColumn) {
  auto texts = readAll(k2020);
  for (auto& t : texts) {
    if (t.name.ends_with("/Move.beh")) {
      t.text = "{\n  \"id\": 1,\n  \"name\": \"Move\",,\n}";
    }
  }
  const auto result = io::PlanLoader().loadTexts(texts);
  ASSERT_FALSE(result.ok());
  bool found = false;
  for (const auto& d : result.diagnostics) {
    found = found || (d.file.ends_with("Move.beh") && d.line == 3 && d.isError());
  }
  EXPECT_TRUE(found);
}

TEST(BrokenFiles, BehaviourWithWrongFieldType) {
  expectError(
      k2020, "Move.beh", [](json& j) { j["frequency"] = "fast"; },
      "expected an integer, found string", 1568825137528);
}

TEST(BrokenFiles, TaskWithoutId) {
  expectError(
      k2020, "ServiceRobotsTasks.tsk", [](json& j) { j["tasks"][0].erase("id"); },
      "missing element id");
}

TEST(BrokenFiles, RoleWithNonNumericPriority) {
  expectError(
      k2020, "ServiceRobotsRoleSet.rst",
      [](json& j) {
        j["roles"][0]["taskPriorities"]["ServiceRobotsTasks.tsk#1555601344076"] = "high";
      },
      "task priority must be a number", 1554970071387);
}

TEST(BrokenFiles, PlanTypeNamingABehaviour) {
  expectError(
      k2023, "PlanType.pty",
      [](json& j) { j["annotatedPlans"][0]["plan"] = "Attack.beh#1402488848841"; },
      "should name a plan");
}

TEST(BrokenFiles, RepositoryConditionWithoutName) {
  expectError(
      k2023, "ConditionRepository.cnd", [](json& j) { j["conditions"][0]["name"] = ""; },
      "repository condition without a name", 1);
}

TEST(BrokenFiles, PlaceholderWithBadBlackboardAccess) {
  expectError(
      k2023, "PlanPlaceholder.plh", [](json& j) { j["blackboard"][0]["access"] = "rw"; },
      "expected input, output or protected");
}

TEST(BrokenFiles, TransitionNamingAMissingRepositoryCondition) {
  expectError(
      k2023, "BackForth.pml",
      [](json& j) { j["transitions"][0]["condition"] = "ConditionRepository.cnd#123"; },
      "dangling reference");
}

TEST(BrokenFiles, EveryErrorIsCollected) {
  auto texts = readAll(k2020);
  for (auto& t : texts) {
    json j = json::parse(t.text);
    if (t.name.ends_with("/Serve.pml")) {
      j["entryPoints"][0].erase("task");
      j["transitions"][0]["outState"] = 1573418936395;
    } else if (t.name.ends_with("/Move.beh")) {
      j["frequency"] = -1;
    }
    t.text = j.dump();
  }
  const auto result = io::PlanLoader().loadTexts(texts);
  EXPECT_GE(result.errors(), 3u);
}

// Found by fuzz_plan_loader: a number beyond every JSON number type is an out_of_range
// exception of the JSON parser, not a parse_error; it must still be a diagnostic.
TEST(BrokenFiles, NumberTooLargeIsAnErrorNotACrash) {
  const auto result = io::PlanLoader().loadTexts(
      {{"Huge.pty", R"({"id": 1402e89580756, "name": "Huge", "plans": []})"}});
  EXPECT_FALSE(result.ok());
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_EQ(result.diagnostics[0].file, "Huge.pty");
  EXPECT_NE(result.diagnostics[0].reason.find("invalid JSON"), std::string::npos)
      << result.diagnostics[0].toString();
}

TEST(BrokenFiles, UnknownFieldIsAWarningNotAnError) {
  auto texts = readAll(k2020);
  for (auto& t : texts) {
    if (t.name.ends_with("/Move.beh")) {
      json j = json::parse(t.text);
      j["frequncy"] = 10;
      t.text = j.dump();
    }
  }
  const auto result = io::PlanLoader().loadTexts(texts);
  EXPECT_TRUE(result.ok());
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_NE(result.diagnostics[0].reason.find("unknown field 'frequncy'"), std::string::npos);
}

// The canonical format holds everything of both generations: write, read, write again.
TEST(CanonicalFormat, RoundTripsBothGenerations) {
  for (const auto& root : {k2020, k2023}) {
    const auto first = io::PlanLoader().load({root});
    ASSERT_TRUE(first.ok()) << root;
    const json written = io::CanonicalWriter().toJson(*first.model);
    const auto second = io::PlanLoader().loadTexts({{"model.plans.json", written.dump()}});
    for (const auto& d : second.diagnostics) {
      if (d.isError()) {
        ADD_FAILURE() << d.toString();
      }
    }
    ASSERT_TRUE(second.ok());
    EXPECT_EQ(io::CanonicalWriter().toJson(*second.model), written);
    EXPECT_EQ(second.model->elementCount(), first.model->elementCount());
  }
}

TEST(CanonicalFormat, RejectsAnotherFormat) {
  const auto result = io::PlanLoader().loadTexts(
      {{"x.plans.json", R"({"format": "something-else", "version": 1})"}});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.diagnostics[0].reason.find("knowteam-plans"), std::string::npos);
}

}  // namespace
}  // namespace knowteam::engine

namespace knowteam::engine {
namespace {

json runtimeCondition() {
  json quantifier = {{"id", 1006}, {"quantifierType", "all"}, {"scope", 1002}};
  quantifier["sorts"] = json::array({"x"});
  json c = {{"id", 1005}, {"name", "1005"}};
  c["variables"] = json::array({1100});
  c["quantifiers"] = json::array({quantifier});
  return c;
}

// A small 2020 program: Master's state runs Move, configured by a .cfg file.
std::vector<io::PlanText> configured(const json& cfg) {
  const json plan = {
      {"id", 1000},
      {"name", "Master"},
      {"masterPlan", true},
      {"variables", {{{"id", 1100}, {"name", "X"}, {"variableType", "double"}}}},
      {"entryPoints", {{{"id", 1001}, {"task", "t.tsk#2"}, {"state", 1002}, {"plan", 1000}}}},
      {"states",
       {{{"type", "State"},
         {"id", 1002},
         {"name", "S"},
         {"entryPoint", 1001},
         {"parentPlan", 1000},
         {"confAbstractPlanWrappers",
          {{{"id", 1003}, {"abstractPlan", "Move.beh#1004"}, {"configuration", "Fast.cfg#77"}}}},
         {"inTransitions", json::array()},
         {"outTransitions", json::array()}}}},
      {"runtimeCondition", runtimeCondition()},
      {"transitions", json::array()},
      {"synchronisations", json::array()}};
  return {{"plans/Master.pml", plan.dump()},
          {"plans/Move.beh", json{{"id", 1004},
                                  {"name", "Move"},
                                  {"frequency", 30},
                                  {"variables", {{{"id", 1200}, {"name", "Y"}}}}}
                                 .dump()},
          {"tasks/t.tsk",
           json{{"id", 1}, {"name", "t"}, {"tasks", {{{"id", 2}, {"name", "T"}}}}}.dump()},
          {"plans/Fast.cfg", cfg.dump()}};
}

TEST(Configurations2020, ACfgFileGivesParametersToItsOccurrences) {
  const auto result = io::PlanLoader().loadTexts(
      configured({{"id", 77}, {"name", "Fast"}, {"parameters", {{"speed", 3}}}}));
  for (const auto& d : result.diagnostics) {
    ADD_FAILURE() << d.toString();
  }
  ASSERT_TRUE(result.ok());
  const auto& use = result.model->planByName("Master")->states[0].uses[0];
  EXPECT_EQ(use.configurationName, "Fast");
  EXPECT_EQ(use.parameters.at("speed"), 3);
}

TEST(Configurations2020, ABrokenCfgFileIsReported) {
  const auto result = io::PlanLoader().loadTexts(
      configured({{"id", 77}, {"name", "Fast"}, {"parameters", json::array()}}));
  ASSERT_FALSE(result.ok());
  bool found = false;
  for (const auto& d : result.diagnostics) {
    found = found || (d.file == "plans/Fast.cfg" && d.element == 77 &&
                      d.reason.find("expected an object") != std::string::npos);
  }
  EXPECT_TRUE(found);
}

TEST(ConditionScope, VariablesAndQuantifiersStayInTheirPlan) {
  auto texts = configured({{"id", 77}, {"name", "Fast"}, {"parameters", json::object()}});
  json plan = json::parse(texts[0].text);
  plan["runtimeCondition"]["variables"] = {1200};              // the behaviour's variable
  plan["runtimeCondition"]["quantifiers"][0]["scope"] = 2002;  // a state of Other
  texts[0].text = plan.dump();
  texts.push_back(
      {"plans/Other.pml",
       json{{"id", 2000},
            {"name", "Other"},
            {"entryPoints", {{{"id", 2001}, {"task", "t.tsk#2"}, {"state", 2002}, {"plan", 2000}}}},
            {"states", {{{"type", "State"}, {"id", 2002}, {"name", "O"}, {"entryPoint", 2001}}}}}
           .dump()});
  const auto result = io::PlanLoader().loadTexts(texts);
  ASSERT_FALSE(result.ok());
  std::string all;
  for (const auto& d : result.diagnostics) {
    all += d.toString() + "\n";
  }
  EXPECT_NE(all.find("uses variable 'Y', which is not a variable of 'Master'"), std::string::npos)
      << all;
  EXPECT_NE(
      all.find(
          "[element 1006] quantifier of '1005' ranges over element 2002, which is not 'Master'"),
      std::string::npos)
      << all;
}

}  // namespace
}  // namespace knowteam::engine
