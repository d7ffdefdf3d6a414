#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "knowteam/dialogue/AccessPolicy.hpp"
#include "knowteam/dialogue/GuardedProgram.hpp"

using namespace knowteam;
using namespace knowteam::dialogue;

namespace {

class AccessPolicyTest : public ::testing::Test {
 protected:
  AccessPolicyTest() {
    policy.teachers = {teacher.id, teachingTeammate.id};
    policy.sharedPredicates = {"at/2", "-at/2"};
  }

  // What the policy says to `text` Informed by `from` as act 7.
  std::optional<std::string> inform(const Peer& from, const std::string& text) const {
    const auto guard = Clingo::Function("informed", {Clingo::Number(7)});
    return policy.checkInform(from, guardProgram(text, guard, "inform 7 from " + from.name));
  }

  // The refusal of donatello's Inform naming `predicate` in `statement` at line:column `at`.
  std::string refusal(const std::string& predicate, const std::string& statement,
                      const std::string& at) const {
    std::string shared;
    for (const auto& p : policy.sharedPredicates) {
      shared += (shared.empty() ? "" : ", ") + p;
    }
    return "teammate donatello may not share " + predicate + " (in the " + statement +
           " at inform 7 from donatello:" + at + "; shared predicates: " + shared + ")";
  }

  Peer teacher{AgentId::fromName("alice"), "alice", "", PeerRole::Human};
  Peer stranger{AgentId::fromName("mallory"), "mallory", "", PeerRole::Human};
  Peer teammate{AgentId::fromName("donatello"), "donatello", "", PeerRole::Teammate};
  Peer teachingTeammate{AgentId::fromName("raphael"), "raphael", "", PeerRole::Teammate};
  AccessPolicy policy;
};

}  // namespace

TEST_F(AccessPolicyTest, ATeammatesConstraintOverAPrivatePredicateIsRefusedNamingItAndTheLine) {
  EXPECT_EQ(inform(teammate, "at(r1, hall).\n  :- open(door1)."),
            refusal("open/1", "constraint", "2:3"));
}

TEST_F(AccessPolicyTest, ATeammatesWeakConstraintOverAPrivatePredicateIsRefused) {
  EXPECT_EQ(inform(teammate, ":~ at(X, hall), broken(X). [1@0, X]"),
            refusal("broken/1", "weak constraint", "1:1"));
}

TEST_F(AccessPolicyTest, ATeammatesMinimizeOverAPrivatePredicateIsRefusedAtItsElement) {
  EXPECT_EQ(inform(teammate, "#minimize{ 1,X : at(X, hall); 2,X : busy(X) }."),
            refusal("busy/1", "#minimize/#maximize element", "1:31"));
}

TEST_F(AccessPolicyTest, ARuleWithASharedHeadButAPrivateBodyIsRefused) {
  EXPECT_EQ(inform(teammate, "at(X, hall) :- robot(X)."), refusal("robot/1", "rule", "1:1"));
}

TEST_F(AccessPolicyTest, AClassicallyNegatedPredicateIsNotThePositiveOne) {
  policy.sharedPredicates.insert("open/1");
  EXPECT_EQ(inform(teammate, "at(r1, hall) :- -open(door1)."), refusal("-open/1", "rule", "1:1"))
      << "-at/2 and open/1 are shared, -open/1 is not";
  policy.sharedPredicates.erase("open/1");
  policy.sharedPredicates.insert("-open/1");
  EXPECT_EQ(inform(teammate, "at(r1, hall).\n-open(door1). open(door2)."),
            "teammate donatello may not share open/1 (in the fact at inform 7 from donatello:2:15; "
            "shared predicates: -at/2, -open/1, at/2)");
}

TEST_F(AccessPolicyTest, APrivatePredicateInABodyAggregateElementIsRefused) {
  EXPECT_EQ(inform(teammate, "at(r1, hall) :- #count{ X : at(X, hall), secret(X) } > 0."),
            refusal("secret/1", "rule", "1:1"));
  EXPECT_EQ(inform(teammate, "at(r1, hall) :- 1 { key(X) : at(X, hall) }."),
            refusal("key/1", "rule", "1:1"));
}

TEST_F(AccessPolicyTest, AChoiceHeadWithAPrivateConditionIsRefused) {
  EXPECT_EQ(inform(teammate, "{ at(X, hall) : robot(X) }."), refusal("robot/1", "rule", "1:1"));
  EXPECT_EQ(inform(teammate, "#count{ X : at(X, hall) : robot(X) } = 1."),
            refusal("robot/1", "rule", "1:1"));
}

TEST_F(AccessPolicyTest, APrivatePredicateInAConditionalLiteralIsRefused) {
  EXPECT_EQ(inform(teammate, "at(r1, hall) :- at(X, dock) : charged(X)."),
            refusal("charged/1", "rule", "1:1"));
}

TEST_F(AccessPolicyTest, APoolIsCheckedAlternativeByAlternative) {
  EXPECT_EQ(inform(teammate, "at(r1, hall; r2, dock)."), std::nullopt);
  EXPECT_EQ(inform(teammate, "at(r1; r2, hall)."), refusal("at/1", "fact", "1:1"))
      << "`at(r1; r2, hall)` is at(r1) or at(r2, hall)";
  EXPECT_EQ(inform(teammate, "at(r1, hall; r2)."), refusal("at/1", "fact", "1:1"));
}

TEST_F(AccessPolicyTest, AFullySharedProgramIsAccepted) {
  EXPECT_EQ(inform(teammate,
                   "at(r1, hall).\n"
                   "-at(r2, hall).\n"
                   "at(f(x), y).\n"
                   "at(X, hall) :- at(X, dock), not -at(X, hall), X != r3, #true.\n"
                   "at(N, hall) :- at(M, dock), N = M + 1, N = 1..5.\n"
                   ":- at(r1, dock), at(r1, hall).\n"
                   ":~ at(X, hall). [1@0, X]\n"
                   "#maximize{ 1,X : at(X, dock) }.\n"
                   "{ at(r4, Y) : at(r5, Y) } :- #sum{ 1,X : at(X, Y) } > 1, at(r6, Y).\n"),
            std::nullopt);
}

TEST_F(AccessPolicyTest, ATeacherMayUseAnything) {
  const std::string anything =
      "open(door1). :- broken(X). :~ busy(X). [1@0, X] #minimize{ 1,X : cost(X) }.\n"
      "{ secret(X) : robot(X) }. key(X) :- #count{ Y : owner(X, Y) } > 1.";
  EXPECT_EQ(inform(teacher, anything), std::nullopt);
  EXPECT_EQ(inform(teachingTeammate, anything), std::nullopt);
}

TEST_F(AccessPolicyTest, AHumanWhoIsNoTeacherIsRefused) {
  EXPECT_EQ(inform(stranger, "at(r1, hall)."), "mallory may not teach this agent");
}

TEST_F(AccessPolicyTest, FactsParsedByTheCallerAreCheckedByTheirPredicates) {
  const auto at = kb::Signature::of(Clingo::Function("at", {Clingo::Id("r1"), Clingo::Id("h")}));
  const auto open = kb::Signature::of(Clingo::Function("open", {Clingo::Id("door1")}));
  EXPECT_EQ(policy.checkFacts(teammate, {at}), std::nullopt);
  EXPECT_EQ(policy.checkFacts(teammate, {at, open}),
            "teammate donatello may not share open/1 (shared predicates: -at/2, at/2)");
  EXPECT_EQ(policy.checkFacts(stranger, {at}), "mallory may not teach this agent");
}
