// Mappings from buffers to knowledge (a real clingo knowledge base, solved and asked) and to the
// blackboard: perceptions become externals and turn false again when they expire or are
// replaced; retractable facts; undeclared externals; atom templates.
#include <gtest/gtest.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/engine/runtime/Blackboard.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/worldmodel/Mappings.hpp"
#include "knowteam/worldmodel/WorldModel.hpp"

using namespace knowteam;
using namespace knowteam::worldmodel;
using namespace std::chrono_literals;
using nlohmann::json;

namespace {

constexpr const char* kCups =
    "cup(c1;c2). colour(red;blue).\n"
    "#external seen(C,Col,X,Y) : cup(C), colour(Col), X=0..9, Y=0..9.\n"
    "visible(C) :- seen(C,_,_,_).\n";

Clingo::Symbol sym(const char* text) {
  return Clingo::parse_term(text);
}

json sighting(const char* cup, const char* colour, int x, int y) {
  return {{"cup", cup}, {"colour", colour}, {"x", x}, {"y", y}};
}

struct Mapping : ::testing::Test {
  Mapping() {
    kb.add("base", {}, kCups);
    kb.ground("base");
  }

  // Solves the knowledge base and says whether `atom` holds in every model (there is one).
  bool holds(const char* atom) {
    const auto result = kb.solve();
    EXPECT_EQ(result.models.size(), 1u);
    return kb.truthValue(sym(atom)) == kb::Truth::True;
  }

  SimulatedClock clock;
  std::shared_ptr<MemorySink> logs = std::make_shared<MemorySink>();
  kb::KnowledgeBase kb;
  engine::Blackboard board;
  WorldModel model{clock, {&kb, &board}, Logger("robot", logs)};
};

}  // namespace

TEST_F(Mapping, TheNewestValidSightingOfEachCupBecomesAnExternalAndExpiryTurnsItFalse) {
  auto& sightings = model.addBuffer<json>("sightings", 32, 5s);
  model.addNode(
      {"seen", {"sightings"}, {}, Trigger::newInput()},
      externalMapping("sightings", "cup", AtomTemplate::parse("seen({cup},{colour},{x},{y})")));

  sightings.add(sighting("c1", "red", 3, 4));
  model.step();
  EXPECT_TRUE(holds("seen(c1,red,3,4)"));
  EXPECT_TRUE(holds("visible(c1)"));
  EXPECT_FALSE(holds("visible(c2)"));

  clock.advance(2s);
  sightings.add(sighting("c2", "blue", 0, 0));
  model.step();
  EXPECT_TRUE(holds("seen(c1,red,3,4)"));
  EXPECT_TRUE(holds("seen(c2,blue,0,0)"));

  // c1's sighting was taken at 0 s: valid up to 5 s, false from the first step after that,
  // without any new input.
  EXPECT_EQ(model.nextWakeUp(), TimePoint{} + 5s + 1ns);
  clock.advance(3s);
  model.step();
  EXPECT_TRUE(holds("seen(c1,red,3,4)"));
  clock.advance(1ns);
  model.step();
  EXPECT_FALSE(holds("seen(c1,red,3,4)"));
  EXPECT_FALSE(holds("visible(c1)"));
  EXPECT_TRUE(holds("seen(c2,blue,0,0)"));

  clock.advance(2s);  // c2 expires too
  model.step();
  EXPECT_FALSE(holds("visible(c2)"));
  EXPECT_EQ(model.nextWakeUp(), std::nullopt);
  EXPECT_EQ(model.statistics("seen").errors, 0u);
}

TEST_F(Mapping, ANewerSightingOfTheSameCupTurnsTheOldAtomFalse) {
  auto& sightings = model.addBuffer<json>("sightings", 32, 5s);
  model.addNode(
      {"seen", {"sightings"}, {}, Trigger::newInput()},
      externalMapping("sightings", "cup", AtomTemplate::parse("seen({cup},{colour},{x},{y})")));
  sightings.add(sighting("c1", "red", 3, 4));
  model.step();
  clock.advance(1s);
  sightings.add(sighting("c1", "red", 5, 4));
  model.step();
  EXPECT_FALSE(holds("seen(c1,red,3,4)"));
  EXPECT_TRUE(holds("seen(c1,red,5,4)"));

  // The same atom again changes nothing in the knowledge base; its expiry is now later.
  clock.advance(1s);
  sightings.add(sighting("c1", "red", 5, 4));
  const auto calls = model.knowledgeStatistics()->assignCalls;
  model.step();
  EXPECT_EQ(model.knowledgeStatistics()->assignCalls, calls);
  clock.advance(4s);  // the newest (5,4) is 4 s old: it still holds
  model.step();
  EXPECT_TRUE(holds("seen(c1,red,5,4)"));
}

TEST_F(Mapping, TheMappingsOfOneStepSetTheirExternalsWithOneCall) {
  auto& a = model.addBuffer<json>("a", 4, 0s);
  auto& b = model.addBuffer<json>("b", 4, 0s);
  const auto atom = AtomTemplate::parse("seen({cup},{colour},{x},{y})");
  model.addNode({"fromA", {"a"}, {}, Trigger::newInput()}, externalMapping("a", "cup", atom));
  model.addNode({"fromB", {"b"}, {}, Trigger::newInput()}, externalMapping("b", "cup", atom));
  a.add(sighting("c1", "red", 1, 1));
  b.add(sighting("c2", "blue", 2, 2));
  model.step();
  const auto stats = *model.knowledgeStatistics();
  EXPECT_EQ(stats.assignCalls, 1u);
  EXPECT_EQ(stats.externalsAssigned, 2u);
  EXPECT_TRUE(holds("visible(c1)"));
  EXPECT_TRUE(holds("visible(c2)"));
}

TEST_F(Mapping, AnUndeclaredExternalIsLoggedOnceCountedAndDoesNotStopTheOthers) {
  auto& sightings = model.addBuffer<json>("sightings", 32, 5s);
  model.addNode(
      {"seen", {"sightings"}, {}, Trigger::newInput()},
      externalMapping("sightings", "cup", AtomTemplate::parse("seen({cup},{colour},{x},{y})")));
  sightings.add(sighting("c1", "red", 20, 4));  // x = 20: outside what the program declares
  sightings.add(sighting("c2", "blue", 1, 1));
  model.step();
  EXPECT_TRUE(holds("seen(c2,blue,1,1)"));
  ASSERT_EQ(model.rejectedExternals(), std::vector<Clingo::Symbol>{sym("seen(c1,red,20,4)")});
  EXPECT_EQ(logs->count("cannot set 'seen(c1,red,20,4)'"), 1u);
  EXPECT_EQ(model.knowledgeStatistics()->externalsRejected, 1u);

  // Set again (false, when it expires): counted, tried on its own, not logged again.
  clock.advance(2s);
  sightings.add(sighting("c2", "red", 2, 2));
  model.step();
  clock.advance(4s);
  model.step();
  EXPECT_EQ(model.knowledgeStatistics()->externalsRejected, 2u);
  EXPECT_EQ(logs->count("cannot set 'seen(c1,red,20,4)'"), 1u);
  EXPECT_TRUE(holds("seen(c2,red,2,2)"));
  EXPECT_FALSE(holds("seen(c2,blue,1,1)"));
  EXPECT_EQ(model.statistics("seen").errors, 0u);  // the knowledge base refused, not the node
}

TEST_F(Mapping, ATypedBufferMapsThroughCppFunctions) {
  struct Sighting {
    std::string cup;
    std::string colour;
    int x, y;
  };
  auto& sightings = model.addBuffer<Sighting>("sightings", 8, 1s);
  model.addNode({"seen", {"sightings"}, {}, Trigger::newInput()},
                std::make_unique<AtomMapping<Sighting>>(
                    "sightings", KnowledgeTarget::External, [](const Sighting& s) { return s.cup; },
                    [](const Sighting& s) {
                      return Clingo::Function(
                          "seen", {Clingo::Id(s.cup.c_str()), Clingo::Id(s.colour.c_str()),
                                   Clingo::Number(s.x), Clingo::Number(s.y)});
                    }));
  sightings.add({"c2", "red", 7, 7});
  model.step();
  EXPECT_TRUE(holds("seen(c2,red,7,7)"));
  clock.advance(2s);
  model.step();
  EXPECT_FALSE(holds("seen(c2,red,7,7)"));
}

TEST_F(Mapping, RetractableFactsNeedNoDeclarationAndStopHoldingWhenTheyExpire) {
  kb.add("rooms", {}, "room(kitchen;office). near(R) :- robotIn(R), room(R).");
  kb.ground("rooms");
  auto& where = model.addBuffer<json>("where", 4, 1s);
  model.addNode({"robotIn", {"where"}, {}, Trigger::newInput()},
                factMapping("where", "", AtomTemplate::parse("robotIn({room})")));
  where.add({{"room", "kitchen"}});
  model.step();
  EXPECT_TRUE(holds("near(kitchen)"));

  clock.advance(500ms);
  where.add({{"room", "office"}});  // no key: only the newest entry counts
  model.step();
  EXPECT_FALSE(holds("near(kitchen)"));
  EXPECT_TRUE(holds("near(office)"));

  clock.advance(2s);
  model.step();
  EXPECT_FALSE(holds("near(office)"));
  where.add({{"room", "kitchen"}});  // declared once, reused
  model.step();
  EXPECT_TRUE(holds("near(kitchen)"));
  EXPECT_EQ(model.knowledgeStatistics()->factsDeclared, 2u);
  EXPECT_EQ(model.knowledgeStatistics()->externalsRejected, 0u);
}

TEST_F(Mapping, AddedFactsStayForGood) {
  auto& objects = model.addBuffer<int>("objects", 4, 1s);
  model.addNode({"exists", {"objects"}, {}, Trigger::newInput()}, [] {
    struct Exists final : Node {
      void run(NodeContext& c) override {
        for (const auto& e : c.input<int>("objects").validEntries(c.now())) {
          c.knowledge().addFact(Clingo::Function("object", {Clingo::Number(e.value)}));
        }
      }
    };
    return std::make_unique<Exists>();
  }());
  objects.add(1);
  objects.add(2);
  model.step();
  clock.advance(5s);
  objects.add(2);  // added already: not again
  model.step();
  EXPECT_TRUE(holds("object(1)"));
  EXPECT_TRUE(holds("object(2)"));
  EXPECT_EQ(model.knowledgeStatistics()->factsAdded, 2u);
}

TEST_F(Mapping, TheBlackboardMappingKeepsTheNewestValidValueAndErasesItWhenItExpires) {
  auto& pose = model.addBuffer<json>("pose", 4, 1s);
  model.addNode({"pose", {"pose"}, {}, Trigger::newInput()}, blackboardMapping("pose", "pose"));
  model.step();
  EXPECT_FALSE(board.has("pose"));
  pose.add({{"x", 1}, {"y", 2}});
  model.step();
  EXPECT_EQ(board.get("pose"), (json{{"x", 1}, {"y", 2}}));
  clock.advance(600ms);
  pose.add({{"x", 3}, {"y", 2}});
  model.step();
  EXPECT_EQ(board.get("pose"), (json{{"x", 3}, {"y", 2}}));
  clock.advance(1s);
  model.step();
  EXPECT_EQ(board.get("pose"), (json{{"x", 3}, {"y", 2}}));  // exactly 1 s old: valid
  clock.advance(1ns);
  model.step();
  EXPECT_FALSE(board.has("pose"));
}

TEST_F(Mapping, AMappingWithoutAKnowledgeBaseFailsItsRuns) {
  WorldModel alone(clock, {}, Logger("robot", logs));
  auto& sightings = alone.addBuffer<json>("sightings", 4, 1s);
  alone.addNode({"seen", {"sightings"}, {}, Trigger::newInput()},
                externalMapping("sightings", "cup", AtomTemplate::parse("seen({cup})")));
  sightings.add({{"cup", "c1"}});
  alone.step();
  EXPECT_EQ(alone.statistics("seen").errors, 1u);
  EXPECT_NE(alone.statistics("seen").lastError.find("has none"), std::string::npos);
}

TEST_F(Mapping, AnEntryThatCannotBeMappedFailsTheRunButNotTheOtherKeys) {
  auto& sightings = model.addBuffer<json>("sightings", 8, 5s);
  model.addNode(
      {"seen", {"sightings"}, {}, Trigger::newInput()},
      externalMapping("sightings", "cup", AtomTemplate::parse("seen({cup},{colour},{x},{y})")));
  sightings.add(sighting("c2", "blue", 1, 2));
  sightings.add({{"cup", "c1"}, {"colour", "red"}, {"x", 3.5}, {"y", 1}});
  model.step();
  EXPECT_TRUE(holds("seen(c2,blue,1,2)"));
  const auto stats = model.statistics("seen");
  EXPECT_EQ(stats.errors, 1u);
  EXPECT_NE(stats.lastError.find("field 'x' is 3.5"), std::string::npos) << stats.lastError;
}

TEST(AtomTemplate, FieldsBecomeConstantsStringsAndNumbers) {
  const auto t = AtomTemplate::parse("p({a},{b},{c},{d},q({e.f}))");
  EXPECT_EQ(t.fields(), (std::vector<std::string>{"a", "b", "c", "d", "e.f"}));
  const json value = {{"a", "red"}, {"b", "Red Cup"}, {"c", -3}, {"d", true}, {"e", {{"f", 2.0}}}};
  EXPECT_EQ(t.instantiate(value).to_string(), "p(red,\"Red Cup\",-3,true,q(2))");
  EXPECT_EQ(toSymbol("c1", "x"), Clingo::Id("c1"));
  EXPECT_EQ(toSymbol("C1", "x"), Clingo::String("C1"));
  EXPECT_EQ(toSymbol("say \"hi\"", "x").string(), std::string("say \"hi\""));
  EXPECT_THROW(toSymbol(json(1e12), "x"), InputError);
  EXPECT_THROW(toSymbol(json::array(), "x"), InputError);
  EXPECT_THROW(toSymbol(json(), "x"), InputError);
}

TEST(AtomTemplate, MalformedTemplatesAreRefusedWithWhatIsWrong) {
  EXPECT_THROW(AtomTemplate::parse("seen({cup}"), InputError);       // clingo: no term
  EXPECT_THROW(AtomTemplate::parse("seen({cup)"), InputError);       // no closing brace
  EXPECT_THROW(AtomTemplate::parse("seen({1x})"), InputError);       // not a field name
  EXPECT_THROW(AtomTemplate::parse("seen(a})"), InputError);         // stray brace
  EXPECT_THROW(AtomTemplate::parse("42"), InputError);               // no atom
  EXPECT_THROW(AtomTemplate::parse("seen(\"{cup}\")"), InputError);  // inside a string
  try {
    AtomTemplate::parse("seen({cup}").instantiate(json::object());
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("atom template 'seen({cup}'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(AtomTemplate::parse("seen({cup})").instantiate({{"colour", "red"}}), InputError);
}
