// The plugin loader against the fixture plugins of tests/plugins/: each kind of bad plugin is
// refused with its file named, several at once in one error, and a refused set registers nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "knowteam/agent/PluginLoader.hpp"
#include "knowteam/worldmodel/NodeRegistry.hpp"

namespace knowteam::agent {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::SizeIs;
namespace fs = std::filesystem;

const fs::path kGood = KNOWTEAM_FIXTURE_GOOD;
const fs::path kOtherVersion = KNOWTEAM_FIXTURE_OTHER_VERSION;
const fs::path kOtherAbi = KNOWTEAM_FIXTURE_OTHER_ABI;
const fs::path kUndefined = KNOWTEAM_FIXTURE_UNDEFINED;
const fs::path kNoSymbol = KNOWTEAM_FIXTURE_NO_SYMBOL;
const fs::path kThrows = KNOWTEAM_FIXTURE_THROWS;
const fs::path kTwiceA = KNOWTEAM_FIXTURE_TWICE_A;
const fs::path kTwiceB = KNOWTEAM_FIXTURE_TWICE_B;
const fs::path kOther = KNOWTEAM_FIXTURE_OTHER;
const fs::path kNotAPlugin = KNOWTEAM_FIXTURE_NOT_A_PLUGIN;

class PluginLoaderTest : public ::testing::Test {
 protected:
  std::vector<std::string> load(const std::vector<fs::path>& files) {
    return loader.load(files, registrar);
  }
  bool hasBehaviour(const std::string& name) const {
    return registry.findBehaviour({name}) != nullptr;
  }

  engine::ImplementationRegistry registry = engine::ImplementationRegistry::withStandardLibrary();
  PluginRegistrar registrar{registry};
  PluginLoader loader;
};

TEST_F(PluginLoaderTest, AGoodPluginLoadsAndRegistersItsBehavioursAndCondition) {
  EXPECT_THAT(load({kGood}), IsEmpty());
  EXPECT_TRUE(hasBehaviour("WriteMark"));
  EXPECT_TRUE(hasBehaviour("CountModels"));
  EXPECT_NE(registry.findCondition({"MarkWritten"}), nullptr);
  EXPECT_TRUE(hasBehaviour("Idle"));  // the standard library stays
  ASSERT_THAT(loader.plugins(), SizeIs(1));
  const auto& p = loader.plugins().front();
  EXPECT_EQ(p.file, kGood);
  EXPECT_EQ(p.stamp.name, "fixture_good");
  EXPECT_EQ(p.stamp.version, kVersion);
  EXPECT_THAT(p.behaviours, ::testing::UnorderedElementsAre("WriteMark", "CountModels"));
  EXPECT_THAT(p.conditions, ::testing::ElementsAre("MarkWritten"));
}

TEST_F(PluginLoaderTest, AMissingFileIsRefusedWithItsName) {
  EXPECT_THAT(load({"/nonexistent/libnothing.so"}),
              ::testing::ElementsAre("/nonexistent/libnothing.so: no such file"));
}

TEST_F(PluginLoaderTest, AFileThatIsNoSharedObjectIsRefused) {
  const auto problems = load({kNotAPlugin});
  ASSERT_THAT(problems, SizeIs(1));
  EXPECT_THAT(problems[0], AllOf(HasSubstr(kNotAPlugin.string()),
                                 HasSubstr("is not a shared object (no ELF header)")));
}

TEST_F(PluginLoaderTest, APluginOfAnotherVersionIsRefusedBeforeAnyOfItsCodeRuns) {
  ::unsetenv("fixture_other_version_ran");
  const auto problems = load({kOtherVersion});
  ASSERT_THAT(problems, SizeIs(1));
  EXPECT_THAT(problems[0],
              AllOf(HasSubstr(kOtherVersion.string() + ": "),
                    HasSubstr(std::string("built against KnowTeam 0.0.9, this is ") + kVersion),
                    HasSubstr("not opened")));
  EXPECT_EQ(std::getenv("fixture_other_version_ran"), nullptr)
      << "a static initialiser of the refused plugin ran";
  EXPECT_FALSE(hasBehaviour("fixture_other_version"));
}

TEST_F(PluginLoaderTest, APluginOfAnotherPluginInterfaceIsRefused) {
  const auto problems = load({kOtherAbi});
  ASSERT_THAT(problems, SizeIs(1));
  EXPECT_THAT(problems[0], AllOf(HasSubstr(kOtherAbi.string()),
                                 HasSubstr("built for plugin interface 2, this KnowTeam has "
                                           "plugin interface 1")));
}

TEST_F(PluginLoaderTest, AnUndefinedSymbolIsRefusedWithTheDynamicLinkersMessage) {
  const auto problems = load({kUndefined});
  ASSERT_THAT(problems, SizeIs(1));
  EXPECT_THAT(
      problems[0],
      AllOf(HasSubstr(kUndefined.string() + ": "),
            HasSubstr("undefined symbol: fixtureNobodyDefines() (_Z20fixtureNobodyDefinesv)")));
}

TEST_F(PluginLoaderTest, ALibraryWithoutTheRegistrationSymbolIsRefusedUnopened) {
  ::unsetenv("fixture_no_symbol_ran");
  const auto problems = load({kNoSymbol});
  ASSERT_THAT(problems, SizeIs(1));
  EXPECT_THAT(problems[0], AllOf(HasSubstr(kNoSymbol.string()), HasSubstr("no registration symbol"),
                                 HasSubstr("knowteam_plugin_v1")));
  EXPECT_EQ(std::getenv("fixture_no_symbol_ran"), nullptr);
}

TEST_F(PluginLoaderTest, ARegistrationThatThrowsIsRefusedWithItsMessage) {
  const auto problems = load({kThrows});
  ASSERT_THAT(problems, SizeIs(1));
  EXPECT_THAT(problems[0],
              AllOf(HasSubstr(kThrows.string()),
                    HasSubstr("registration failed: the fixture's registration fails on purpose")));
  EXPECT_FALSE(hasBehaviour("fixture_throws"));  // registered before it threw
}

TEST_F(PluginLoaderTest, TwoPluginsRegisteringOneBehaviourAreRefusedNamingBothFiles) {
  const auto problems = load({kTwiceA, kTwiceB});
  ASSERT_THAT(problems, SizeIs(1));
  EXPECT_THAT(problems[0], AllOf(HasSubstr(kTwiceB.string() + ": behaviour 'Twice'"),
                                 HasSubstr("registered by " + kTwiceA.string() + " too")));
  EXPECT_FALSE(hasBehaviour("Twice"));
}

TEST_F(PluginLoaderTest, AFileListedTwiceIsRefused) {
  EXPECT_THAT(load({kOther, kOther}), ::testing::ElementsAre(kOther.string() + ": listed twice"));
}

TEST_F(PluginLoaderTest, SeveralBadPluginsGiveOneErrorListingEveryProblem) {
  const std::vector<fs::path> files{kGood,      kOtherVersion, "/nonexistent/libnothing.so",
                                    kUndefined, kNoSymbol,     kThrows};
  try {
    loader.loadOrThrow(files, registrar);
    FAIL() << "expected a PluginError";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.problems(), SizeIs(5));
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("5 problem(s) with the plugins"));
    for (const auto& bad :
         {kOtherVersion, fs::path("/nonexistent/libnothing.so"), kUndefined, kNoSymbol, kThrows}) {
      EXPECT_THAT(what, HasSubstr("\n  " + bad.string() + ": ")) << bad;
    }
    EXPECT_THAT(what, HasSubstr("plugins given (none was kept):\n  " + kGood.string()));
    EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), 5 + 1 + 6);
  }
}

TEST_F(PluginLoaderTest, NothingIsRegisteredWhenASetIsRefused) {
  worldmodel::NodeRegistry nodes = worldmodel::NodeRegistry::withStandardNodes();
  const auto typesBefore = nodes.types();
  const auto behavioursBefore = registry.behaviourNames();
  PluginRegistrar withNodes(registry, &nodes);
  EXPECT_THAT(loader.load({kGood, kOther, kThrows}, withNodes), SizeIs(1));
  EXPECT_EQ(registry.behaviourNames(), behavioursBefore);
  EXPECT_EQ(registry.findCondition({"MarkWritten"}), nullptr);
  EXPECT_EQ(nodes.types(), typesBefore);
  EXPECT_THAT(loader.plugins(), IsEmpty());
  // The same loader takes a good set afterwards.
  EXPECT_THAT(loader.load({kGood, kOther}, withNodes), IsEmpty());
  EXPECT_TRUE(hasBehaviour("WriteMark"));
  EXPECT_TRUE(hasBehaviour("fixture_other"));
  EXPECT_EQ(nodes.types(), typesBefore);
}

TEST_F(PluginLoaderTest, AFactoryKeepsItsPluginLoadedAfterTheLoaderIsGone) {
  engine::ImplementationRegistry copy;
  {
    PluginLoader scoped;
    ASSERT_THAT(scoped.load({kOther}, registrar), IsEmpty());
    copy = registry;
  }
  registry = engine::ImplementationRegistry();
  const auto* factory = copy.findBehaviour({"fixture_other"});
  ASSERT_NE(factory, nullptr);
  EXPECT_NE((*factory)(), nullptr);  // its code is still mapped
}

TEST(PluginStampTest, IsReadFromTheFileWithoutOpeningIt) {
  const auto stamp = readPluginStamp(kOtherVersion);
  ASSERT_TRUE(stamp.has_value());
  EXPECT_EQ(stamp->version, "0.0.9");
  EXPECT_EQ(stamp->abi, 1u);
  EXPECT_EQ(stamp->name, "fixture_other_version");
  EXPECT_EQ(stamp->stdlib, PluginStamp::runtime().stdlib);
  EXPECT_FALSE(readPluginStamp(kNoSymbol).has_value());
  EXPECT_THROW(readPluginStamp(kNotAPlugin), InputError);
}

TEST(PluginStampTest, OnlyTheSameVersionInterfaceAndCppLibraryAreCompatible) {
  auto stamp = PluginStamp::runtime();
  EXPECT_THAT(incompatibilities(stamp), IsEmpty());
  stamp.compiler = "Clang 99";  // another compiler of the same C++ library is fine
  EXPECT_THAT(incompatibilities(stamp), IsEmpty());
  stamp.stdlib = "libc++";
  stamp.abi = 7;
  stamp.version = "9.9.9";
  EXPECT_THAT(incompatibilities(stamp), SizeIs(3));
  EXPECT_FALSE(PluginStamp::parse("not a stamp").has_value());
  EXPECT_FALSE(PluginStamp::parse("knowteam-plugin;abi=x").has_value());
  const auto parsed =
      PluginStamp::parse("knowteam-plugin;abi=1;version=0.1.0;stdlib=s;compiler=c;name=n");
  ASSERT_TRUE(parsed.has_value());
  EXPECT_EQ(parsed->name, "n");
}

}  // namespace
}  // namespace knowteam::agent
