#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

#include "knowteam/core/ConfigNode.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/testing/ErrorOf.hpp"
#include "knowteam/testing/ScratchFolder.hpp"

using namespace knowteam;
using knowteam::testing::errorOf;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

ConfigNode parse(std::string_view text) {
  return ConfigNode::parse(text, "robot.yaml", "/etc/knowteam");
}

class ConfigFileTest : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& text) const {
    const auto path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  knowteam::testing::ScratchFolder scratch_{"core-config"};
  const fs::path& dir_ = scratch_.path();
};

}  // namespace

// --- locations --------------------------------------------------------------------------------

TEST(ConfigNode, LocatesAValueByFileLineColumnAndKeyPath) {
  const auto root = parse("identity: leo.identity\nplans:\n  folders: plans\n  master: [a, b]\n");
  const auto e = errorOf([&] { root["plans"]["master"].asString(); });
  EXPECT_STREQ(e.what(), "robot.yaml:4:11 [plans.master]: must be a string");
  EXPECT_EQ(e.where().file, "robot.yaml");
  EXPECT_EQ(e.where().line, 4u);
  EXPECT_EQ(e.where().column, 11u);
  EXPECT_EQ(e.where().element, "plans.master");
}

TEST(ConfigNode, NamesListElementsByIndexInTheKeyPath) {
  const auto root = parse("worldModel:\n  buffers:\n    - capacity: 3\n    - capacity: -1\n");
  const auto buffers = root["worldModel"]["buffers"].items();
  ASSERT_EQ(buffers.size(), 2u);
  const auto e = errorOf([&] { buffers[1]["capacity"].asCount(); });
  EXPECT_EQ(e.where().element, "worldModel.buffers[1].capacity");
  EXPECT_EQ(e.where().line, 4u);
  EXPECT_EQ(buffers[1].keyPath(), "worldModel.buffers[1]");
}

TEST(ConfigNode, LocatesAnEmptyValueAtItsKey) {
  const auto root = parse("a: 1\nname:\nb: 2\n");
  const auto e = errorOf([&] { root["name"].asString(); });
  EXPECT_EQ(e.where().line, 2u);
  EXPECT_EQ(e.where().column, 1u);
}

TEST(ConfigNode, ReportsASyntaxErrorWithFileLineAndColumn) {
  const auto e = errorOf([] { parse("a: 1\nb: [1, 2\nc: 3\n"); });
  EXPECT_EQ(e.where().file, "robot.yaml");
  EXPECT_GT(e.where().line, 0u);
  EXPECT_GT(e.where().column, 0u);
  const auto e2 = errorOf([] { parse("a: b: c\n"); });
  EXPECT_EQ(e2.where().line, 1u);
  EXPECT_THAT(e2.what(), HasSubstr("robot.yaml:1:"));
}

// --- maps ---------------------------------------------------------------------------------------

TEST(ConfigNode, SaysWhichRequiredKeyIsMissingAtTheMap) {
  const auto root = parse("identity: x\nplans:\n  folders: plans\n");
  const auto e = errorOf([&] { root["plans"]["master"]; });
  EXPECT_EQ(e.message(), "missing key 'master'");
  EXPECT_EQ(e.where().element, "plans");
  EXPECT_EQ(e.where().line, 3u);
}

TEST(ConfigNode, FindsOptionalKeysAndTreatsNullAsAbsent) {
  const auto root = parse("a: 1\nb: ~\nc:\n");
  EXPECT_TRUE(root.has("a"));
  EXPECT_TRUE(root.has("b"));
  EXPECT_TRUE(root.has("c"));
  EXPECT_FALSE(root.has("d"));
  EXPECT_TRUE(root.find("a").has_value());
  EXPECT_FALSE(root.find("b").has_value());
  EXPECT_FALSE(root.find("c").has_value());
  EXPECT_FALSE(root.find("d").has_value());
  EXPECT_TRUE(root["b"].isNull());
}

TEST(ConfigNode, RefusesAnUnknownKeyAndSuggestsTheNearest) {
  const auto root = parse("identity: x\nteacher: [ann]\n");
  const auto e = errorOf([&] { root.allowOnly({"identity", "teachers", "peers"}); });
  EXPECT_EQ(e.message(), "unknown key 'teacher' (did you mean 'teachers'?)");
  EXPECT_EQ(e.where().line, 2u);
  EXPECT_EQ(e.where().column, 1u);
  EXPECT_EQ(e.where().element, "teacher");
}

TEST(ConfigNode, SuggestsNothingWhenNoKnownKeyIsClose) {
  const auto root = parse("plans:\n  zzzzzz: 1\n");
  const auto e = errorOf([&] { root["plans"].allowOnly({"master", "folders"}); });
  EXPECT_EQ(e.message(), "unknown key 'zzzzzz'");
  EXPECT_EQ(e.where().element, "plans.zzzzzz");
}

TEST(ConfigNode, AllowsOnlyKnownKeysFromAVectorToo) {
  const auto root = parse("a: 1\nb: 2\n");
  EXPECT_NO_THROW(root.allowOnly(std::vector<std::string>{"a", "b", "c"}));
  EXPECT_THROW(root.allowOnly(std::vector<std::string>{"a"}), InputError);
}

TEST(ConfigNode, RefusesATopLevelListWhereAMapIsExpected) {
  const auto root = parse("- a\n- b\n");
  const auto e = errorOf([&] { root.allowOnly({"a"}); });
  EXPECT_EQ(e.message(), "must be a map");
  EXPECT_THROW(root.has("a"), InputError);
  EXPECT_THROW(root["a"], InputError);
  EXPECT_THROW(root.find("a"), InputError);
  EXPECT_THROW(parse("just text").allowOnly({"a"}), InputError);
}

TEST(ConfigNode, RefusesDuplicateKeysWithTheLineOfTheSecond) {
  const auto e = errorOf([] { parse("name: a\nteam: t\nname: b\n"); });
  EXPECT_EQ(e.message(), "duplicate key 'name'");
  EXPECT_EQ(e.where().line, 3u);
  EXPECT_EQ(e.where().element, "name");
  const auto nested = errorOf([] { parse("{\"plans\": {\"master\": \"a\", \"master\": \"b\"}}"); });
  EXPECT_EQ(nested.message(), "duplicate key 'master'");
  EXPECT_EQ(nested.where().element, "plans.master");
}

TEST(ConfigNode, ListsEntriesInFileOrder) {
  const auto root = parse("z: 1\na: 2\nm: 3\n");
  const auto entries = root.entries();
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].first, "z");
  EXPECT_EQ(entries[1].first, "a");
  EXPECT_EQ(entries[2].first, "m");
  EXPECT_EQ(entries[2].second.keyPath(), "m");
  EXPECT_EQ(entries[2].second.asCount(), 3u);
}

TEST(ConfigNode, RefusesItemsOfAMapOrScalar) {
  const auto root = parse("a: {b: 1}\nc: x\n");
  EXPECT_EQ(errorOf([&] { root["a"].items(); }).message(), "must be a list");
  EXPECT_EQ(errorOf([&] { root["c"].items(); }).message(), "must be a list");
}

// --- scalars ------------------------------------------------------------------------------------

TEST(ConfigNode, ReadsStringsButNotMapsOrLists) {
  const auto root = parse("a: text\nb: 42\nc: \"quoted\"\nd: {x: 1}\ne: [1]\n");
  EXPECT_EQ(root["a"].asString(), "text");
  EXPECT_EQ(root["b"].asString(), "42");
  EXPECT_EQ(root["c"].asString(), "quoted");
  EXPECT_EQ(errorOf([&] { root["d"].asString(); }).message(), "must be a string");
  EXPECT_EQ(errorOf([&] { root["e"].asString(); }).message(), "must be a string");
  EXPECT_EQ(root.stringOr("a", "fallback"), "text");
  EXPECT_EQ(root.stringOr("zz", "fallback"), "fallback");
}

TEST(ConfigNode, ReadsFiniteNumbersOnly) {
  const auto root = parse(
      "a: 1.5\nb: -3\nc: 1e3\nd: abc\ne: .nan\nf: .inf\ng: -.inf\nh: \"5\"\ni: 0x10\nj: 1e400\n");
  EXPECT_DOUBLE_EQ(root["a"].asNumber(), 1.5);
  EXPECT_DOUBLE_EQ(root["b"].asNumber(), -3);
  EXPECT_DOUBLE_EQ(root["c"].asNumber(), 1000);
  EXPECT_DOUBLE_EQ(root["i"].asNumber(), 16);
  EXPECT_THAT(errorOf([&] { root["d"].asNumber(); }).message(), HasSubstr("must be a number"));
  EXPECT_THAT(errorOf([&] { root["e"].asNumber(); }).message(), HasSubstr("finite"));
  EXPECT_THAT(errorOf([&] { root["f"].asNumber(); }).message(), HasSubstr("finite"));
  EXPECT_THAT(errorOf([&] { root["g"].asNumber(); }).message(), HasSubstr("finite"));
  EXPECT_THAT(errorOf([&] { root["h"].asNumber(); }).message(), HasSubstr("must be a number"));
  EXPECT_THAT(errorOf([&] { root["j"].asNumber(); }).message(), HasSubstr("finite"));
}

TEST(ConfigNode, ChecksTheRangeOfANumber) {
  const auto root = parse("frequency: 2000\nlow: 0\nok: 30\n");
  const auto e = errorOf([&] { root["frequency"].asNumber(0.001, 1000); });
  EXPECT_EQ(e.message(), "must be between 0.001 and 1000, not 2000");
  EXPECT_EQ(e.where().element, "frequency");
  EXPECT_DOUBLE_EQ(root["ok"].asNumber(0.001, 1000), 30);
  EXPECT_DOUBLE_EQ(root.numberOr("missing", 7, 0, 10), 7);
  EXPECT_THROW(root.numberOr("low", 7, 1, 10), InputError);
}

TEST(ConfigNode, ReadsIntegersWithinARange) {
  const auto root = parse("a: -5\nb: 3.0\nc: 2.5\nd: 99999999999999999999\ne: 0o17\n");
  EXPECT_EQ(root["a"].asInteger(-10, 10), -5);
  EXPECT_EQ(root["b"].asInteger(-10, 10), 3);
  EXPECT_EQ(root["e"].asInteger(0, 100), 15);
  EXPECT_THAT(errorOf([&] { root["a"].asInteger(0, 10); }).message(),
              HasSubstr("between 0 and 10"));
  EXPECT_THAT(errorOf([&] { root["c"].asInteger(0, 10); }).message(), HasSubstr("whole number"));
  EXPECT_THROW(root["d"].asInteger(INT64_MIN, INT64_MAX), InputError);
}

TEST(ConfigNode, ReadsCountsAndRefusesNegativesFractionsWordsAndHugeValues) {
  const auto root = parse(
      "a: 4\nb: -1\nc: 1.5\nd: abc\ne: 9223372036854775808\nf: 9223372036854775807\ng: 1e30\n"
      "h: 0\n");
  EXPECT_EQ(root["a"].asCount(), 4u);
  EXPECT_EQ(root["f"].asCount(), 9223372036854775807u);
  EXPECT_EQ(root["h"].asCount(), 0u);
  EXPECT_THAT(errorOf([&] { root["b"].asCount(); }).message(), HasSubstr("negative"));
  EXPECT_THAT(errorOf([&] { root["c"].asCount(); }).message(), HasSubstr("whole number"));
  EXPECT_THAT(errorOf([&] { root["d"].asCount(); }).message(), HasSubstr("must be a number"));
  EXPECT_THAT(errorOf([&] { root["e"].asCount(); }).message(), HasSubstr("at most"));
  EXPECT_THAT(errorOf([&] { root["g"].asCount(); }).message(), HasSubstr("at most"));
  EXPECT_THAT(errorOf([&] { root["h"].asCount(1); }).message(), HasSubstr("at least 1"));
  EXPECT_EQ(root.countOr("missing", 9), 9u);
  EXPECT_EQ(root.countOr("a", 9), 4u);
}

TEST(ConfigNode, ReadsYamlBooleans) {
  const auto root = parse(
      "a: true\nb: false\nc: yes\nd: no\ne: on\nf: off\ng: True\nh: maybe\ni: \"true\"\nj: 1\n");
  EXPECT_TRUE(root["a"].asBool());
  EXPECT_FALSE(root["b"].asBool());
  EXPECT_TRUE(root["c"].asBool());
  EXPECT_FALSE(root["d"].asBool());
  EXPECT_TRUE(root["e"].asBool());
  EXPECT_FALSE(root["f"].asBool());
  EXPECT_TRUE(root["g"].asBool());
  EXPECT_THAT(errorOf([&] { root["h"].asBool(); }).message(), HasSubstr("true or false"));
  EXPECT_THROW(root["i"].asBool(), InputError);
  EXPECT_THROW(root["j"].asBool(), InputError);
  EXPECT_TRUE(root.boolOr("missing", true));
  EXPECT_FALSE(root.boolOr("b", true));
}

TEST(ConfigNode, ReadsSecondsAsADuration) {
  const auto root = parse("a: 0.25\nb: -1\nc: 1e12\n");
  EXPECT_EQ(root["a"].asSeconds(), std::chrono::milliseconds(250));
  EXPECT_THAT(errorOf([&] { root["b"].asSeconds(); }).message(), HasSubstr("at least 0"));
  EXPECT_THAT(errorOf([&] { root["c"].asSeconds(); }).message(), HasSubstr("at most"));
  EXPECT_THROW(root["a"].asSeconds(1), InputError);
}

TEST(ConfigNode, ResolvesRelativePathsAgainstTheFilesFolder) {
  const auto root = parse("a: plans/serve\nb: /abs/x\nc: ../up\nd: \"\"\n");
  EXPECT_EQ(root["a"].asPath(), fs::path("/etc/knowteam/plans/serve"));
  EXPECT_EQ(root["b"].asPath(), fs::path("/abs/x"));
  EXPECT_EQ(root["c"].asPath(), fs::path("/etc/up"));
  EXPECT_THROW(root["d"].asPath(), InputError);
  EXPECT_EQ(root.base(), fs::path("/etc/knowteam"));
  EXPECT_EQ(root.file(), "robot.yaml");
}

TEST(ConfigNode, ReadsAStringOrAListOfStrings) {
  const auto root = parse("one: a\nmany: [a, b]\nbad: {x: 1}\nnested: [[a]]\npaths: [x, /y]\n");
  EXPECT_EQ(root["one"].asStrings(), (std::vector<std::string>{"a"}));
  EXPECT_EQ(root["many"].asStrings(), (std::vector<std::string>{"a", "b"}));
  EXPECT_THROW(root["bad"].asStrings(), InputError);
  EXPECT_EQ(errorOf([&] { root["nested"].asStrings(); }).where().element, "nested[0]");
  EXPECT_EQ(root["paths"].asPaths(), (std::vector<fs::path>{"/etc/knowteam/x", "/y"}));
  EXPECT_EQ(root["one"].asPaths(), (std::vector<fs::path>{"/etc/knowteam/a"}));
}

TEST(ConfigNode, ReadsAMapOfScalars) {
  const auto root = parse("caps: {speed: 2, arm: yes}\nbad: {x: [1]}\n");
  const auto caps = root["caps"].asStringMap();
  EXPECT_EQ(caps.at("speed"), "2");
  EXPECT_EQ(caps.at("arm"), "yes");
  EXPECT_EQ(errorOf([&] { root["bad"].asStringMap(); }).where().element, "bad.x");
}

TEST(ConfigNode, ConvertsToJsonByTheCoreSchema) {
  const auto root = parse(
      "i: 42\nneg: -7\nf: 2.5\nt: true\nn: null\ns: text\nq: \"42\"\nqb: 'true'\nyes11: yes\n"
      "tagged: !!str 5\nlist: [1, a, {k: v}]\nbig: 18446744073709551615\ninf: .inf\n");
  const auto j = root.asJson();
  EXPECT_EQ(j["i"], 42);
  EXPECT_TRUE(j["i"].is_number_integer());
  EXPECT_EQ(j["neg"], -7);
  EXPECT_DOUBLE_EQ(j["f"].get<double>(), 2.5);
  EXPECT_EQ(j["t"], true);
  EXPECT_TRUE(j["n"].is_null());
  EXPECT_EQ(j["s"], "text");
  EXPECT_EQ(j["q"], "42");
  EXPECT_EQ(j["qb"], "true");
  EXPECT_EQ(j["yes11"], "yes");
  EXPECT_EQ(j["tagged"], "5");
  EXPECT_EQ(j["list"], nlohmann::json::parse(R"([1, "a", {"k": "v"}])"));
  EXPECT_EQ(j["big"].get<std::uint64_t>(), 18446744073709551615u);
  EXPECT_EQ(j["inf"], ".inf");
}

// --- JSON is YAML -------------------------------------------------------------------------------

TEST(ConfigNode, ParsesAJsonAgentConfiguration) {
  const std::string json = R"({
	"identity": "leonardo.identity",
	"inbox": "tcp://127.0.0.1:7301",
	"outbox": "tcp://127.0.0.1:7302",
	"journal": "leonardo.journal",
	"programs": ["world.lp"],
	"peers": [{"identity": "ann.identity", "role": "human"}],
	"teachers": ["ann"],
	"freshnessWindowSeconds": 30,
	"requestBudget": {"groundRules": 100000, "groundMilliseconds": 500},
	"note": "caf\u00e9 \/ \"quoted\""
})";
  const auto root = ConfigNode::parse(json, "leonardo.json", "/cfg");
  EXPECT_EQ(root["identity"].asPath(), fs::path("/cfg/leonardo.identity"));
  EXPECT_EQ(root["peers"].items().at(0)["role"].asString(), "human");
  EXPECT_EQ(root["requestBudget"]["groundRules"].asCount(), 100000u);
  EXPECT_DOUBLE_EQ(root["freshnessWindowSeconds"].asNumber(), 30);
  EXPECT_EQ(root["note"].asString(), "caf\xc3\xa9 / \"quoted\"");
  EXPECT_EQ(root["peers"].items().at(0)["role"].location().line, 7u);
  EXPECT_EQ(root.asJson()["requestBudget"]["groundMilliseconds"], 500);
}

TEST(ConfigNode, ParsesCompactJson) {
  const auto root = parse(R"({"a":1,"b":[true,null,"x"],"c":{"d":-2.5e-3}})");
  EXPECT_EQ(root.asJson(),
            nlohmann::json::parse(R"({"a":1,"b":[true,null,"x"],"c":{"d":-2.5e-3}})"));
}

// --- files and hostile input
// ----------------------------------------------------------------------

TEST_F(ConfigFileTest, LoadsAFileWithItsFolderAsBase) {
  const auto path = write("robot.yaml", "# a robot\nidentity: leo.identity  # its key\n");
  const auto root = ConfigNode::loadFile(path);
  EXPECT_EQ(root.file(), path.string());
  EXPECT_EQ(root.base(), dir_);
  EXPECT_EQ(root["identity"].asPath(), dir_ / "leo.identity");
  const auto e = errorOf([&] { root["identity"].asNumber(); });
  EXPECT_EQ(e.where().file, path.string());
  EXPECT_EQ(e.where().line, 2u);
}

TEST_F(ConfigFileTest, ReadsAnEmptyFileAsAnEmptyMap) {
  const auto root = ConfigNode::loadFile(write("empty.yaml", ""));
  EXPECT_TRUE(root.isMap());
  EXPECT_TRUE(root.entries().empty());
  EXPECT_NO_THROW(root.allowOnly({"a"}));
  EXPECT_EQ(errorOf([&] { root["identity"]; }).message(), "missing key 'identity'");
  EXPECT_TRUE(ConfigNode::loadFile(write("comments.yaml", "# nothing\n\n")).isMap());
}

TEST_F(ConfigFileTest, SaysThatADirectoryIsADirectory) {
  const auto e = errorOf([&] { ConfigNode::loadFile(dir_); });
  EXPECT_THAT(e.message(), HasSubstr("is a directory"));
  EXPECT_EQ(e.where().file, dir_.string());
}

TEST_F(ConfigFileTest, SaysThatAMissingFileCannotBeOpened) {
  const auto e = errorOf([&] { ConfigNode::loadFile(dir_ / "nope.yaml"); });
  EXPECT_THAT(e.message(), HasSubstr("cannot open"));
  EXPECT_THAT(e.message(), HasSubstr("No such file"));
}

TEST(ConfigNode, RefusesTabsInIndentationWithALocation) {
  const auto e = errorOf([] {
    const auto root = parse("plans:\n\tmaster: a\n");
    root["plans"]["master"].asString();
  });
  EXPECT_EQ(e.where().file, "robot.yaml");
  EXPECT_GT(e.where().line, 0u);
}

TEST(ConfigNode, RefusesASecondDocument) {
  const auto e = errorOf([] { parse("a: 1\n---\nb: 2\n"); });
  EXPECT_THAT(e.message(), HasSubstr("more than one"));
}

TEST(ConfigNode, RefusesAnAliasThatContainsItself) {
  const auto e = errorOf([] { parse("a: &x [*x]\n"); });
  EXPECT_THAT(e.message(), HasSubstr("nested too deeply"));
}

TEST(ConfigNode, RefusesAliasesThatExpandBeyondReason) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) {
      text += (k ? ", *a" : "*a") + std::to_string(i - 1);
    }
    text += "]\n";
  }
  EXPECT_THAT(errorOf([&] { parse(text); }).message(), HasSubstr("too large"));
}

TEST(ConfigNode, RefusesTextTheParserMakesNoProgressOn) {
  // yaml-cpp reads a stray ',' at the top as an endless stream of empty documents.
  const auto e = errorOf([] {
    parse(
        ",>\xff"
        "a{?] #|'a{");
  });
  EXPECT_EQ(e.where().file, "robot.yaml");
  EXPECT_THROW(parse(","), InputError);
  EXPECT_TRUE(parse("a: 1\n---\n").has("a"));  // a trailing empty document is harmless
}

TEST(ConfigNode, RefusesNestingDeeperThanReason) {
  EXPECT_THROW(parse(std::string(100000, '[')), InputError);
  EXPECT_THROW(parse(std::string(500, '[') + std::string(500, ']')), InputError);
}

TEST(ConfigNode, RefusesComplexKeys) {
  const auto e = errorOf([] { parse("? [a, b]\n: c\n"); });
  EXPECT_THAT(e.message(), HasSubstr("a key must be a string"));
}

TEST(ConfigNode, NeverCrashesOnGarbage) {
  std::mt19937 random(20240611);
  const std::string alphabet = "ab:-[]{},\"'\n\t #&*!|>?%@`\\0.~\x01\xff";
  for (int round = 0; round < 3000; ++round) {
    std::string text;
    const int length = static_cast<int>(random() % 60);
    for (int i = 0; i < length; ++i) {
      text +=
          round % 2 == 0 ? alphabet[random() % alphabet.size()] : static_cast<char>(random() % 256);
    }
    try {
      const auto root = ConfigNode::parse(text, "garbage.yaml");
      (void)root.asJson();
      if (root.isMap()) {
        for (const auto& [key, value] : root.entries()) {
          (void)value.asJson();
          try {
            (void)value.asCount();
          } catch (const InputError&) {
          }
          try {
            (void)value.asStrings();
          } catch (const InputError&) {
          }
        }
        try {
          root.allowOnly({"a", "b"});
        } catch (const InputError&) {
        }
      }
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, "garbage.yaml");
    }
  }
}

TEST(ConfigNode, CopiesShareTheDocument) {
  std::optional<ConfigNode> kept;
  {
    const auto root = parse("a: {b: [1, 2]}\n");
    kept = root["a"]["b"];
  }
  EXPECT_EQ(kept->items().at(1).asCount(), 2u);
  ConfigNode copy = *kept;
  copy = kept->items().at(0);
  EXPECT_EQ(copy.asCount(), 1u);
  EXPECT_EQ(copy.keyPath(), "a.b[0]");
}

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(editDistance("teacher", "teachers"), 1u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("abc", "abc"), 0u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("inbxo", "inbox"), 1u);
}

TEST(NearestWord, SuggestsCloseWordsAndAbbreviationsOnly) {
  const std::vector<std::string> known = {"groundRules", "groundMilliseconds", "solveMilliseconds"};
  EXPECT_EQ(nearestWord("groundMillis", known), "groundMilliseconds");
  EXPECT_EQ(nearestWord("groundRule", known), "groundRules");
  EXPECT_EQ(nearestWord("solveMiliseconds", known), "solveMilliseconds");
  EXPECT_EQ(nearestWord("budget", known), std::nullopt);
  EXPECT_EQ(nearestWord("gro", known), std::nullopt);
  EXPECT_EQ(nearestWord("x", {}), std::nullopt);
}

TEST(ConfigNode, SuggestsTheKeyThatAnAbbreviationStandsFor) {
  const auto root = parse("knowledge: {clingoArgs: []}\n");
  EXPECT_EQ(errorOf([&] {
              root["knowledge"].allowOnly({"clingoArguments", "solvePeriodSeconds"});
            }).message(),
            "unknown key 'clingoArgs' (did you mean 'clingoArguments'?)");
}
