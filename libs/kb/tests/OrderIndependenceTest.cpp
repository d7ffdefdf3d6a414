// The knowledge base's models are those of its live program grounded in one step, whatever the
// order it was taught in; clingo itself, on a fresh Control, is the oracle.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <sstream>

#include "TestSupport.hpp"

using namespace knowteam;
using namespace knowteam::kb;
using knowteam::kb::test::answerSets;
using knowteam::kb::test::sym;

namespace {

using Sets = std::vector<std::string>;

// One statement with a placeholder for the guard literal, so that the same statement can be
// taught guarded and given to the oracle as written.
struct Statement {
  std::string head;  // empty: a constraint
  std::vector<std::string> body;

  std::string text(const std::string& guard) const {
    std::vector<std::string> literals = body;
    if (!guard.empty()) {
      literals.push_back(guard);
    }
    std::string out = head;
    if (!literals.empty()) {
      out += ":-";
      for (std::size_t i = 0; i < literals.size(); ++i) {
        out += (i ? ", " : " ") + literals[i];
      }
    }
    return out + ".";
  }
};

std::string programText(const std::vector<Statement>& statements, const std::string& guard) {
  std::string out;
  for (const auto& s : statements) {
    out += s.text(guard) + "\n";
  }
  return out;
}

// Small random programs over p, q, r, s, t and the constants a, b, c: facts, rules with
// negation, choices and constraints, every variable bound by a positive literal.
class ProgramMaker {
 public:
  explicit ProgramMaker(unsigned seed) : random_(seed) {}

  Statement statement() {
    const std::string x = pick({"a", "b", "c"});
    switch (below(7)) {
      case 0:
      case 1:
        return {predicate() + "(" + x + ")", {}};
      case 2:
        return {predicate() + "(X)", {predicate() + "(X)"}};
      case 3:
        return {predicate() + "(X)", {predicate() + "(X)", "not " + predicate() + "(X)"}};
      case 4:
        return {"{ " + predicate() + "(X) }", {predicate() + "(X)"}};
      case 5:
        return {"", {predicate() + "(" + x + ")", predicate() + "(" + x + ")"}};
      default:
        return {predicate() + "(" + x + ")", {"not " + predicate() + "(" + x + ")"}};
    }
  }
  std::vector<Statement> program(std::size_t maxSize) {
    std::vector<Statement> out(1 + below(maxSize));
    for (auto& s : out) {
      s = statement();
    }
    return out;
  }
  std::size_t below(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(random_);
  }

 private:
  std::string predicate() { return pick({"p", "q", "r", "s", "t"}); }
  std::string pick(std::initializer_list<const char*> options) {
    return *(options.begin() + below(options.size()));
  }
  std::mt19937 random_;
};

// What the oracle's answer sets and the knowledge base's are compared on: no guard atoms.
Sets withoutGuards(const SolveResult& result) {
  SolveResult copy = result;
  for (auto& m : copy.models) {
    std::erase_if(m.symbols, [](Clingo::Symbol s) {
      return s.type() == Clingo::SymbolType::Function && std::string_view(s.name()) == "g";
    });
  }
  auto sets = answerSets(copy);
  sets.erase(std::unique(sets.begin(), sets.end()), sets.end());
  return sets;
}

// clingo on a fresh Control: the whole text grounded in one step, every model.
Sets oracle(const std::string& text, bool* satisfiable = nullptr) {
  Clingo::Control control(
      {"0"}, [](Clingo::WarningCode, char const*) {}, 20);
  control.add("base", {}, text.c_str());
  control.ground({{"base", {}}});
  SolveResult result;
  for (const auto& m : control.solve()) {
    const auto symbols = m.symbols();
    result.models.push_back(Model{{symbols.begin(), symbols.end()}});
  }
  if (satisfiable) {
    *satisfiable = !result.models.empty();
  }
  return answerSets(result);
}

struct Live {
  std::string base;
  std::map<std::string, std::vector<Statement>> lessons;  // by guard, as taught
  std::vector<std::string> order;                         // guards, teaching order

  std::string text() const {
    std::string out = base;
    for (const auto& g : order) {
      out += programText(lessons.at(g), "");
    }
    return out;
  }
  void drop(const std::string& guard) {
    lessons.erase(guard);
    std::erase(order, guard);
  }
};

Lesson lessonOf(int n, const std::vector<Statement>& statements, bool exception) {
  const std::string guard = "g(" + std::to_string(n) + ")";
  Lesson l;
  l.section = "lesson" + std::to_string(n);
  l.guard = sym(guard.c_str());
  l.text = "#external " + guard + ".\n" + programText(statements, guard);
  l.origin = "lesson " + std::to_string(n);
  l.exception = exception;
  return l;
}

// One random session: a base program, then Informs, exceptions, further base programs and
// releases; after every step the models are compared with the oracle's.
void runSession(unsigned seed) {
  SCOPED_TRACE("seed " + std::to_string(seed));
  ProgramMaker make(seed);
  std::ostringstream history;  // what was taught, for the failure message
  KnowledgeBase kb;
  Live live;
  live.base = programText(make.program(3), "");
  history << "base " << live.base << "\n";
  kb.add("base", {}, live.base, "base");
  kb.ground("base");
  int next = 1;
  for (int step = 0; step < 8; ++step) {
    const auto what = make.below(10);
    if (what < 6) {  // an Inform, or an exception
      const auto statements = make.program(3);
      const bool exception = what == 5;
      const int n = next++;
      const auto lesson = lessonOf(n, statements, exception);
      history << "teach " << lesson.text << (exception ? " (exception)\n" : "\n");
      const auto outcome = kb.teach(lesson);
      bool sat = false;
      oracle(live.text() + programText(statements, ""), &sat);
      if (outcome.accepted) {
        for (auto g : outcome.overridden) {
          live.drop(g.to_string());
        }
        live.lessons[lesson.guard.to_string()] = statements;
        live.order.push_back(lesson.guard.to_string());
        bool stillSat = false;
        oracle(live.text(), &stillSat);
        EXPECT_TRUE(stillSat) << "accepted, but the live program has no answer set";
      } else {
        EXPECT_FALSE(sat) << "refused although consistent:\n" << live.text() << lesson.text;
      }
      if (outcome.accepted && outcome.overridden.empty()) {
        EXPECT_TRUE(sat) << "accepted although inconsistent";
      }
    } else if (what < 8 && !live.order.empty()) {  // a release
      const auto guard = live.order[make.below(live.order.size())];
      history << "forget " << guard << "\n";
      kb.forget(sym(guard.c_str()));
      live.drop(guard);
    } else {  // a further base program
      const auto statements = make.program(2);
      const auto section = "base" + std::to_string(next++);
      // A base program is not checked for consistency: it is the robot's own.
      history << "add " << section << " " << programText(statements, "") << "\n";
      kb.add(section, {}, programText(statements, ""), section);
      kb.ground(section);
      live.base += programText(statements, "");
    }
    SolveOptions all;
    all.models = 0;
    EXPECT_EQ(withoutGuards(kb.solve(all)), oracle(live.text())) << "after step " << step << ":\n"
                                                                 << history.str();
    if (::testing::Test::HasFailure()) {
      return;
    }
  }
}

}  // namespace

TEST(OrderIndependence, ARuleTaughtBeforeAFactAppliesToIt) {
  KnowledgeBase kb;
  kb.add("base", {}, "cup(c1). cup(c2).");
  kb.ground("base");
  ASSERT_TRUE(kb.teach(lessonOf(1, {{"graspable(X)", {"cup(X)"}}}, false)).accepted);
  ASSERT_TRUE(kb.teach(lessonOf(2, {{"cup(c3)", {}}}, false)).accepted);
  EXPECT_EQ(kb.statistics().oneStepGroundings, 1u);  // cup/1 is read by the taught rule
  kb.solve();
  EXPECT_EQ(knowteam::kb::test::strings(kb.filter(FilterQuery::parse("graspable(wildcard)")).inAll),
            (std::vector<std::string>{"graspable(c1)", "graspable(c2)", "graspable(c3)"}));
}

TEST(OrderIndependence, AFactThatBreaksAnEarlierConstraintIsRefused) {
  KnowledgeBase kb;
  kb.add("base", {}, "machine(m1).");
  kb.ground("base");
  ASSERT_TRUE(kb.teach(lessonOf(1, {{"", {"broken(m1)"}}}, false)).accepted);
  const auto before = answerSets(kb.solve());
  const auto outcome = kb.teach(lessonOf(2, {{"broken(m1)", {}}}, false));
  EXPECT_FALSE(outcome.accepted);
  EXPECT_NE(outcome.reason.find("inconsistent"), std::string::npos) << outcome.reason;
  EXPECT_EQ(answerSets(kb.solve()), before);
  EXPECT_EQ(kb.lessons().size(), 1u);
}

TEST(OrderIndependence, AnExceptionSwitchesOffTheConstraintItContradicts) {
  KnowledgeBase kb;
  kb.add("base", {}, "machine(m1).");
  kb.ground("base");
  ASSERT_TRUE(kb.teach(lessonOf(1, {{"", {"broken(m1)"}}}, false)).accepted);
  ASSERT_TRUE(kb.teach(lessonOf(2, {{"fine(m1)", {}}}, false)).accepted);
  const auto outcome = kb.teach(lessonOf(3, {{"broken(m1)", {}}}, true));
  ASSERT_TRUE(outcome.accepted) << outcome.reason;
  ASSERT_EQ(outcome.overridden.size(), 1u);
  EXPECT_EQ(outcome.overridden[0].to_string(), "g(1)");
  EXPECT_EQ(kb.lessons().size(), 2u);
}

TEST(OrderIndependence, AnExceptionSwitchesOffOnlyWhatItMayOverride) {
  KnowledgeBase kb;
  ASSERT_TRUE(kb.teach(lessonOf(1, {{"", {"broken(m1)"}}}, false)).accepted);
  auto lesson = lessonOf(2, {{"broken(m1)", {}}}, true);
  lesson.mayOverride = [](Clingo::Symbol) { return false; };
  const auto outcome = kb.teach(lesson);
  EXPECT_FALSE(outcome.accepted);
  EXPECT_EQ(kb.lessons().size(), 1u);
}

TEST(OrderIndependence, AParameterisedSectionGroundedAgainForANewObjectStaysIncremental) {
  KnowledgeBase kb;
  kb.add("robot", {"n"}, "robot(n). mobile(n) :- robot(n), not -mobile(n). #external -mobile(n).");
  kb.ground("robot", {sym("leonardo")});
  kb.ground("robot", {sym("raphael")});
  EXPECT_EQ(answerSets(kb.solve()),
            Sets{"mobile(leonardo) mobile(raphael) robot(leonardo) robot(raphael)"});
  EXPECT_EQ(kb.statistics().oneStepGroundings, 0u);
}

TEST(OrderIndependence, RandomSessionsMatchClingoOnTheLiveProgramInOneStep) {
  for (unsigned seed = 1; seed <= 300; ++seed) {
    try {
      runSession(seed);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "seed " << seed << ": " << e.what();
    }
    if (::testing::Test::HasFailure()) {
      return;
    }
  }
}
