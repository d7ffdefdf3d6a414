#include <gtest/gtest.h>

#include "knowteam/commonsense/AspName.hpp"
#include "knowteam/commonsense/ConceptNormaliser.hpp"
#include "knowteam/commonsense/ConceptUri.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {
namespace {

TEST(ConceptUri, ParsesTermPosAndSense) {
  const auto c = ConceptUri::parse("/c/en/glass/n/wn/artifact");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->language, "en");
  EXPECT_EQ(c->text, "glass");
  EXPECT_EQ(c->pos, "n");
  EXPECT_EQ(c->sense, "wn/artifact");
  EXPECT_EQ(c->term(), "/c/en/glass");
  EXPECT_EQ(c->uri(), "/c/en/glass/n/wn/artifact");
  EXPECT_FALSE(ConceptUri::parse("/r/IsA"));
  EXPECT_FALSE(ConceptUri::parse("/c/en"));
  EXPECT_FALSE(ConceptUri::parse("http://example.org/cup"));
}

TEST(ConceptUri, TextBecomesConceptNetSpelling) {
  EXPECT_EQ(conceptUri("Coffee  Cup"), "/c/en/coffee_cup");
  EXPECT_EQ(conceptUri("tasse", "fr"), "/c/fr/tasse");
  EXPECT_EQ(conceptUri("/c/en/cup/n"), "/c/en/cup/n");
  EXPECT_EQ(relationUri("AtLocation"), "/r/AtLocation");
  EXPECT_EQ(relationName("/r/dbpedia/genus"), "dbpedia/genus");
  EXPECT_EQ(displayText("/c/en/living_room/n"), "living room");
}

TEST(ConceptNormaliser, TrimsPossessivesArticlesAndPlurals) {
  const ConceptNormaliser n;
  // The thesis's own examples (§13.3).
  EXPECT_EQ(n.normaliseText("your_own_kitchen"), "kitchen");
  EXPECT_EQ(n.normaliseText("forks"), "fork");
  EXPECT_EQ(n.normaliseText("the_kitchen"), "kitchen");
  EXPECT_EQ(n.normaliseText("you_be_thirsty"), "thirsty");
  EXPECT_EQ(n.normaliseText("be_hungry"), "hungry");
  EXPECT_EQ(n.normaliseText("bars_of_soap"), "bars_of_soap");
  EXPECT_EQ(n.normaliseText("matches"), "match");
  EXPECT_EQ(n.normaliseText("glasses"), "glasses");  // the spectacles stay
  EXPECT_EQ(n.normaliseText("glass"), "glass");
  EXPECT_EQ(n.normaliseText("berries"), "berry");
  EXPECT_EQ(n.normaliseText("knives"), "knife");
  EXPECT_EQ(n.normaliseText("bus"), "bus");
  EXPECT_EQ(n.normaliseText("dishes"), "dish");
  EXPECT_EQ(n.normaliseText("a"), "a");  // a lone filler stays: nothing would be left
  EXPECT_EQ(n.normaliseUri("/c/en/forks/n/wn/artifact"), "/c/en/fork");
  EXPECT_EQ(n.normaliseUri("/r/IsA"), "/r/IsA");
  const ConceptNormaliser none({false, false});
  EXPECT_EQ(none.normaliseText("your_own_forks"), "your_own_forks");
}

TEST(AspName, PlainTermsStayReadable) {
  EXPECT_EQ(toAspConstant("cup"), "cup");
  EXPECT_EQ(toAspConstant("hold_liquids"), "hold_liquids");
  EXPECT_EQ(toAspConstant("drinking_out_of"), "drinking_out_of");
}

TEST(AspName, EverythingElseIsEscapedReversibly) {
  EXPECT_EQ(toAspConstant("o'clock"), "oX27clock");
  EXPECT_EQ(toAspConstant("7up"), "nZ7up");
  EXPECT_EQ(toAspConstant("not"), "nZnot");
  EXPECT_EQ(toAspConstant("_x"), "nZ_x");
  EXPECT_EQ(toAspConstant("café"), "cafXC3XA9");
  for (const std::string text : {"cup", "o'clock", "7up", "not", "café", "New-York", "_x",
                                 "a.b,c(d)", "水", "X", "nZ", "uX41", "cs_AtLocation"}) {
    EXPECT_EQ(fromAspConstant(toAspConstant(text)), text) << text;
  }
  EXPECT_THROW(toAspConstant(""), InputError);
  EXPECT_THROW(fromAspConstant("cupX4"), InputError);
  EXPECT_THROW(fromAspConstant("cupXZZ"), InputError);
  EXPECT_THROW(fromAspConstant("Cup"), InputError);
  EXPECT_THROW(fromAspConstant("nZ"), InputError);
}

TEST(AspName, PredicatesFollowTheThesis) {
  EXPECT_EQ(commonsensePredicate("/r/AtLocation"), "cs_AtLocation");
  EXPECT_EQ(commonsensePredicate("/r/dbpedia/genus"), "cs_dbpedia_genus");
  EXPECT_EQ(situationalPredicate("/r/AtLocation"), "atLocation");
  EXPECT_EQ(situationalPredicate("/r/IsA"), "isA");
}

}  // namespace
}  // namespace knowteam::commonsense
