#include <gtest/gtest.h>

#include <algorithm>

#include "TestData.hpp"
#include "knowteam/commonsense/AspName.hpp"
#include "knowteam/commonsense/CommonsenseKnowledge.hpp"
#include "knowteam/commonsense/DumpImporter.hpp"
#include "knowteam/commonsense/WordNetImporter.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/kb/FilterQuery.hpp"

namespace knowteam::commonsense {
namespace {

// household.csv (real ConceptNet weights) and WordNet (its antonyms), built once.
class HouseholdKnowledge : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_TRUE(std::filesystem::exists("/usr/share/wordnet/data.adj"))
        << "WordNet is missing: run scripts/setup.sh (Debian package wordnet-base)";
    file_ = test::cachedStore("household-wordnet", [](const std::filesystem::path& file) {
      ConceptStore store(file);
      importDump(store, test::sharedData("household.csv"));
      importWordNet(store);
    });
  }

  std::vector<std::string> matches(const std::string& templates) {
    std::vector<std::string> out;
    for (const auto& s : kb_.filter(kb::FilterQuery::parse(templates)).inAll) {
      out.push_back(s.to_string());
    }
    return out;
  }
  bool holds(const std::string& atom) {
    return kb_.truthValue(Clingo::parse_term(atom.c_str())) == kb::Truth::True;
  }

  ConceptStore store_{file_, ConceptStore::Mode::ReadOnly};
  kb::KnowledgeBase kb_;
  static inline std::filesystem::path file_;
};

TEST_F(HouseholdKnowledge, FactsAsListing81) {
  AspTranslator translator(store_);
  const auto t = translator.translate(store_.query(EdgeQuery::relFrom("AtLocation", "cup")));
  EXPECT_NE(t.program.find("cs_AtLocation(cup,table,4).\n"), std::string::npos) << t.program;
  EXPECT_NE(t.program.find("cs_AtLocation(cup,shelf,3).\n"), std::string::npos);  // 2.83
  EXPECT_NE(t.program.find("cs_AtLocation(cup,kitchen,2).\n"), std::string::npos);
  EXPECT_EQ(t.facts, 15u);
  const auto coffee = translator.translate(store_.query(EdgeQuery::relTo("AtLocation", "cup")));
  EXPECT_EQ(coffee.program, "cs_AtLocation(coffee,cup,2).\n");
  TranslationOptions fine;
  fine.weightScale = 100;
  AspTranslator scaled(store_, fine);
  EXPECT_NE(scaled.translate(store_.query(EdgeQuery::relFrom("AtLocation", "cup")))
                .program.find("cs_AtLocation(cup,shelf,283)."),
            std::string::npos);
  EXPECT_EQ(translator.weight(0.1549999999999998), 1);  // never 0: every edge counts
  EXPECT_THROW(AspTranslator(store_, TranslationOptions{.weightScale = 0}), InputError);
}

TEST_F(HouseholdKnowledge, ConstantsAreNormalisedAndReversible) {
  AspTranslator translator(store_);
  EXPECT_EQ(translator.constant("/c/en/your_own_kitchen/n"), "kitchen");
  EXPECT_EQ(translator.constant("/c/en/forks"), "fork");
  EXPECT_EQ(translator.constant("/c/en/cafe'"), "cafeX27");
  EXPECT_EQ(AspTranslator::conceptOf("cafeX27"), "/c/en/cafe'");
  EXPECT_EQ(AspTranslator::conceptOf("washing_up_bowl"), "/c/en/washing_up_bowl");
  // Every household concept becomes a constant clingo accepts, and comes back.
  kb::KnowledgeBase kb;
  std::string program;
  for (const auto& e : store_.query(EdgeQuery::connected("glass").withLimit(0))) {
    program += translator.atom(e) + ".\n";
  }
  kb.add("base", {}, program, "<household>");
  kb.ground("base");
  const auto result = kb.solve(1);
  ASSERT_TRUE(result.satisfiable);
  for (const auto& atom : result.models.at(0).symbols) {
    for (const auto& arg : atom.arguments()) {
      if (arg.type() == Clingo::SymbolType::Function) {
        EXPECT_EQ(toAspConstant(fromAspConstant(arg.name())), arg.name());
      }
    }
  }
}

TEST_F(HouseholdKnowledge, SituationalKnowledgeAsListing82) {
  CommonsenseKnowledge ck(kb_, store_);
  ck.addCommonsense(EdgeQuery::relFrom("AtLocation", "cup"));
  ck.observe("blueCup", "cup");
  ck.observe("kitchenTable", "table");
  ck.observe("kitchenShelf", "shelf");
  ck.relate("blueCup", "kitchenTable");
  ck.relate("blueCup", "kitchenShelf");
  kb_.solve();
  // Example "Location of a Cup": atLocation(knownCup, wildcard, wildcard).
  EXPECT_EQ(matches("atLocation(blueCup, wildcard, wildcard)"),
            (std::vector<std::string>{"atLocation(blueCup,kitchenShelf,3)",
                                      "atLocation(blueCup,kitchenTable,4)"}));
  // Example "Searching for Cups": commonsense about cups in general.
  const auto general = matches("cs_AtLocation(cup, wildcard, wildcard)");
  EXPECT_EQ(general.size(), 15u);
  EXPECT_TRUE(std::find(general.begin(), general.end(), "cs_AtLocation(cup,kitchen,2)") !=
              general.end());

  // Rule 9: the exception external says this cup is not on this table.
  ck.exception("AtLocation", "blueCup", "kitchenTable");
  kb_.solve();
  EXPECT_EQ(matches("atLocation(blueCup, wildcard, wildcard)"),
            (std::vector<std::string>{"atLocation(blueCup,kitchenShelf,3)"}));
  EXPECT_TRUE(holds("-atLocation(blueCup,kitchenTable)"));
  ck.exception("AtLocation", "blueCup", "kitchenTable", false);
  kb_.solve();
  EXPECT_TRUE(holds("atLocation(blueCup,kitchenTable,4)"));

  // Sensor knowledge changes: the object is no longer seen as a cup.
  ck.observe("blueCup", "cup", false);
  kb_.solve();
  EXPECT_TRUE(matches("atLocation(blueCup, wildcard, wildcard)").empty());
  EXPECT_THROW(ck.exception("AtLocation", "blueCup", "nowhere"), StateError);
}

TEST_F(HouseholdKnowledge, ExceptionsTaughtByHumans) {
  CommonsenseKnowledge ck(kb_, store_);
  ck.addCommonsense(EdgeQuery::relFrom("AtLocation", "cup"));
  ck.observe("kitchenTable", "table");
  ck.observe("kitchenShelf", "shelf");
  ck.observe("redCup", "cup");
  ck.relate("redCup", "kitchenTable");  // related before the lesson
  ck.observe("yellowCup", "cup");
  // §8.2.3: "there are no cups on a particular table". clingo grounds the lesson with the cups
  // it knows now.
  ck.teachException("-atLocation(X,kitchenTable) :- is(X,cup).");
  ck.relate("yellowCup", "kitchenTable");  // related after the lesson
  ck.observe("greenCup", "cup");           // seen after the lesson
  ck.relate("greenCup", "kitchenTable");
  ck.relate("redCup", "kitchenShelf");
  ck.relate("yellowCup", "kitchenShelf");
  kb_.solve();
  EXPECT_EQ(matches("atLocation(wildcard, wildcard, wildcard)"),
            (std::vector<std::string>{"atLocation(redCup,kitchenShelf,3)",
                                      "atLocation(yellowCup,kitchenShelf,3)"}));
  EXPECT_TRUE(holds("-atLocation(redCup,kitchenTable)"));
  EXPECT_TRUE(holds("-atLocation(greenCup,kitchenTable)"));
  // The commonsense itself is untouched: nothing was retracted.
  EXPECT_TRUE(holds("cs_AtLocation(cup,table,4)"));
  // A lesson clingo cannot parse is refused and changes nothing.
  EXPECT_THROW(ck.teachException("-atLocation(X,kitchenTable) :- is(X,cup"), InputError);
  kb_.solve();
  EXPECT_EQ(matches("atLocation(wildcard, wildcard, wildcard)").size(), 2u);
  EXPECT_THROW(ck.observe("Blue Cup", "cup"), InputError);
}

TEST_F(HouseholdKnowledge, AddingCommonsenseTwiceAddsNothingTwice) {
  CommonsenseKnowledge ck(kb_, store_);
  ck.addCommonsense(EdgeQuery::relFrom("AtLocation", "cup"));
  ck.addCommonsense(EdgeQuery::relFrom("AtLocation", "cup"));
  ck.addCommonsense(EdgeQuery::relTo("AtLocation", "cup"));
  const auto result = kb_.solve();
  ASSERT_TRUE(result.satisfiable);
  EXPECT_EQ(matches("cs_AtLocation(wildcard, wildcard, wildcard)").size(), 16u);
}

std::vector<Edge> glassProperties(ConceptStore& store) {
  return store.query(EdgeQuery::relFrom("HasProperty", "glass"));
}

TEST_F(HouseholdKnowledge, AntonymsOff) {
  AspTranslator translator(store_);
  const auto t = translator.translate(glassProperties(store_));
  // glass HasProperty clear (4.0) and opaque (1.0); clean (2.0) and dirty (2.0). WordNet says
  // clear/opaque and clean/dirty are antonyms.
  ASSERT_EQ(t.conflicts.size(), 2u);
  EXPECT_EQ(translator.atom(t.conflicts[0].heavier), "cs_HasProperty(glass,clear,4)");
  EXPECT_EQ(translator.atom(t.conflicts[0].lighter), "cs_HasProperty(glass,opaque,1)");
  EXPECT_FALSE(t.conflicts[0].tie);
  EXPECT_EQ(translator.atom(t.conflicts[1].heavier), "cs_HasProperty(glass,clean,2)");
  EXPECT_EQ(translator.atom(t.conflicts[1].lighter), "cs_HasProperty(glass,dirty,2)");
  EXPECT_TRUE(t.conflicts[1].tie);
  EXPECT_NE(t.program.find("cs_HasProperty(glass,opaque,1).\n"), std::string::npos);
  EXPECT_NE(t.program.find("cs_HasProperty(glass,clear,4).\n"), std::string::npos);
  EXPECT_EQ(t.dropped, 0u);
  EXPECT_EQ(t.externals, 0u);
}

TEST_F(HouseholdKnowledge, AntonymsKeepHighestWeight) {
  AspTranslator translator(store_, TranslationOptions{.antonyms = AntonymMode::KeepHighestWeight});
  const auto t = translator.translate(glassProperties(store_));
  EXPECT_EQ(t.program.find("cs_HasProperty(glass,opaque"), std::string::npos) << t.program;
  EXPECT_NE(t.program.find("cs_HasProperty(glass,clear,4).\n"), std::string::npos);
  // A tie has no heavier side: both stay, and the conflict is reported.
  EXPECT_NE(t.program.find("cs_HasProperty(glass,clean,2).\n"), std::string::npos);
  EXPECT_NE(t.program.find("cs_HasProperty(glass,dirty,2).\n"), std::string::npos);
  EXPECT_EQ(t.dropped, 1u);
}

TEST_F(HouseholdKnowledge, AntonymsAsExternals) {
  CommonsenseKnowledge ck(kb_, store_, TranslationOptions{.antonyms = AntonymMode::Externals});
  const auto t = ck.addCommonsense(glassProperties(store_));
  EXPECT_NE(t.program.find("#external cs_HasProperty(glass,clear,4). [true]"), std::string::npos);
  EXPECT_NE(t.program.find("#external cs_HasProperty(glass,opaque,1). [false]"), std::string::npos);
  EXPECT_EQ(t.externals, 4u);
  kb_.solve();
  EXPECT_TRUE(holds("cs_HasProperty(glass,clear,4)"));
  EXPECT_FALSE(holds("cs_HasProperty(glass,opaque,1)"));
  EXPECT_TRUE(holds("cs_HasProperty(glass,fragile,1)"));  // not in conflict: a plain fact
  // Someone looks at this glass and says it is opaque after all.
  kb_.assignExternal(Clingo::parse_term("cs_HasProperty(glass,opaque,1)"),
                     Clingo::TruthValue::True);
  kb_.assignExternal(Clingo::parse_term("cs_HasProperty(glass,clear,4)"),
                     Clingo::TruthValue::False);
  kb_.solve();
  EXPECT_TRUE(holds("cs_HasProperty(glass,opaque,1)"));
  EXPECT_FALSE(holds("cs_HasProperty(glass,clear,4)"));
}

}  // namespace
}  // namespace knowteam::commonsense
