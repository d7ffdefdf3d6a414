#include <gtest/gtest.h>

#include "TestSupport.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/kb/FilterQuery.hpp"

using namespace knowteam;
using namespace knowteam::kb;
using knowteam::kb::test::strings;
using knowteam::kb::test::sym;

namespace {
IndexedModel listing75() {
  // Thesis Listing 7.5, the answer set.
  return IndexedModel({sym("a(1)"), sym("b(1)"), sym("c(2)"), sym("d(3)"), sym("a(b(3))"),
                       sym("a(b(3),b(b(2)))"), sym("b(1,a(b(3)))")});
}
}  // namespace

TEST(FilterQuery, Listing75WildcardMatchesAnyTermOfItsPosition) {
  const auto model = listing75();
  EXPECT_EQ(strings(FilterQuery::parse("a(wildcard)").apply(model)),
            (std::vector<std::string>{"a(1)", "a(b(3))"}));
  EXPECT_EQ(strings(FilterQuery::parse("b(wildcard)").apply(model)),
            (std::vector<std::string>{"b(1)"}));
  EXPECT_EQ(strings(FilterQuery::parse("b(1, wildcard)").apply(model)),
            (std::vector<std::string>{"b(1,a(b(3)))"}));
  EXPECT_EQ(strings(FilterQuery::parse("a(wildcard) b(wildcard) b(1, wildcard)").apply(model)),
            (std::vector<std::string>{"a(1)", "a(b(3))", "b(1)", "b(1,a(b(3)))"}));
}

TEST(FilterQuery, WildcardsNestInsideTerms) {
  const auto model = listing75();
  EXPECT_EQ(strings(FilterQuery::parse("a(b(wildcard), b(wildcard))").apply(model)),
            (std::vector<std::string>{"a(b(3),b(b(2)))"}));
  EXPECT_TRUE(FilterQuery::parse("a(b(4))").apply(model).empty());
  EXPECT_EQ(strings(FilterQuery::parse("wildcard").apply(model)).size(), 7u);
}

TEST(FilterQuery, ClassicalNegationIsPartOfTheMatch) {
  const IndexedModel model({sym("p(a)"), sym("-p(b)"), sym("-p(c)")});
  EXPECT_EQ(strings(FilterQuery::parse("p(wildcard)").apply(model)),
            (std::vector<std::string>{"p(a)"}));
  EXPECT_EQ(strings(FilterQuery::parse("-p(wildcard)").apply(model)),
            (std::vector<std::string>{"-p(b)", "-p(c)"}));
  EXPECT_FALSE(matchesTemplate(sym("p(wildcard)"), sym("-p(a)")));
}

TEST(FilterQuery, ArityAndNamesMustAgree) {
  EXPECT_FALSE(matchesTemplate(sym("p(wildcard)"), sym("p(1,2)")));
  EXPECT_FALSE(matchesTemplate(sym("p(wildcard)"), sym("q(1)")));
  EXPECT_TRUE(matchesTemplate(sym("p(1,wildcard)"), sym("p(1,\"text\")")));
  EXPECT_FALSE(matchesTemplate(sym("p(1,wildcard)"), sym("p(2,x)")));
  EXPECT_TRUE(matchesTemplate(sym("p(wildcard)"), sym("p(-3)")));
}

TEST(FilterQuery, AnswersPerModelAndOverAllModels) {
  const std::vector<IndexedModel> models{IndexedModel({sym("p(1)"), sym("p(2)"), sym("q")}),
                                         IndexedModel({sym("p(2)"), sym("p(3)")})};
  const auto answer = FilterQuery::parse("p(wildcard)").apply(models);
  ASSERT_EQ(answer.perModel.size(), 2u);
  EXPECT_EQ(strings(answer.perModel[0]), (std::vector<std::string>{"p(1)", "p(2)"}));
  EXPECT_EQ(strings(answer.perModel[1]), (std::vector<std::string>{"p(2)", "p(3)"}));
  EXPECT_EQ(strings(answer.inAll), (std::vector<std::string>{"p(2)"}));
  EXPECT_EQ(strings(answer.inSome), (std::vector<std::string>{"p(1)", "p(2)", "p(3)"}));
}

TEST(FilterQuery, TruthValueIsTrueFalseOrUnknown) {
  const std::vector<IndexedModel> models{IndexedModel({sym("p(1)"), sym("-q(1)"), sym("r")}),
                                         IndexedModel({sym("p(1)"), sym("-q(1)")})};
  EXPECT_EQ(truthValue(models, sym("p(1)")), Truth::True);
  EXPECT_EQ(truthValue(models, sym("q(1)")), Truth::False);
  EXPECT_EQ(truthValue(models, sym("-q(1)")), Truth::True);
  EXPECT_EQ(truthValue(models, sym("r")), Truth::Unknown);
  EXPECT_EQ(truthValue(models, sym("s")), Truth::Unknown);
  EXPECT_EQ(truthValue({}, sym("p(1)")), Truth::Unknown);
}

TEST(FilterQuery, IndexGroupsBySignature) {
  const IndexedModel model({sym("p(1)"), sym("q(1)"), sym("p(2)"), sym("-p(3)"), sym("p(1,2)")});
  EXPECT_EQ(model.withSignature(Signature::of(sym("p(0)"))).size(), 2u);
  EXPECT_EQ(model.withSignature(Signature::of(sym("-p(0)"))).size(), 1u);
  EXPECT_EQ(model.withSignature(Signature::of(sym("p(0,0)"))).size(), 1u);
  EXPECT_TRUE(model.withSignature(Signature::of(sym("r"))).empty());
  EXPECT_TRUE(model.contains(sym("-p(3)")));
  EXPECT_FALSE(model.contains(sym("p(3)")));
}

TEST(FilterQuery, BadTemplateTextIsAnInputError) {
  EXPECT_THROW(FilterQuery::parse("p(X"), InputError);
  EXPECT_THROW(FilterQuery::parse("p(X)"), InputError);  // variables are not templates
}
