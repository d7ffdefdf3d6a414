#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>
#include <unistd.h>

#include "DialogueTestSupport.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/dialogue/DialogueManager.hpp"

using namespace knowteam;
using namespace knowteam::dialogue;
using namespace knowteam::dialogue::test;

namespace {

class DialogueManagerTest : public ::testing::Test {
 protected:
  DialogueManagerTest()
      : human(Identity::generate("alice")),
        stranger(Identity::generate("mallory")),
        teammate(Identity::generate("donatello")) {
    policy.teachers = {human.id};
    policy.sharedPredicates = {"at/2"};
    kb.add("base", {}, "cup(c1). cup(c2). room(kitchen). { open }. movable(X) :- cup(X), open.");
    kb.ground("base");
  }

  SpeechAct act(Performative p, Content c) {
    SpeechAct a;
    a.id = ++lastId;
    a.sender = human.id;
    a.receivers = {robot};
    a.performative = p;
    a.content = std::move(c);
    return a;
  }

  Status status(const SpeechAct& reply) {
    EXPECT_EQ(reply.performative, Performative::Inform);
    const auto* s = std::get_if<Status>(&reply.content);
    EXPECT_NE(s, nullptr);
    return s ? *s : Status{};
  }

  DialogueManager manager() { return DialogueManager(robot, kb, policy, tasks, clock); }

  Identity human, stranger, teammate;
  AgentId robot = AgentId::fromName("leonardo");
  AccessPolicy policy;
  kb::KnowledgeBase kb;
  TaskQueue tasks;
  SimulatedClock clock;
  std::uint64_t lastId = 0;
};

}  // namespace

TEST_F(DialogueManagerTest, ATaughtRuleDerivesANewFact) {
  auto m = manager();
  const SpeechAct request = act(Performative::Inform, Program{"graspable(X) :- cup(X).", false});
  const SpeechAct reply = m.handle(request, peerOf(human, PeerRole::Human));
  EXPECT_EQ(reply.answers, request.id);
  EXPECT_EQ(reply.receivers, std::vector<AgentId>{human.id});
  EXPECT_TRUE(status(reply).accepted) << status(reply).reason;
  EXPECT_TRUE(holds(kb, "graspable(c1)"));
  EXPECT_TRUE(holds(kb, "graspable(c2)"));
  EXPECT_EQ(m.taught().size(), 1u);
}

TEST_F(DialogueManagerTest, ASyntaxErrorIsRefusedWithClingosMessageAndChangesNothing) {
  auto m = manager();
  const auto before = models(kb);
  const Status s =
      status(m.handle(act(Performative::Inform, Program{"graspable(X :- cup(X).", false}),
                      peerOf(human, PeerRole::Human)));
  EXPECT_FALSE(s.accepted);
  EXPECT_NE(s.reason.find("syntax error"), std::string::npos) << s.reason;
  EXPECT_NE(s.reason.find("from alice:1:"), std::string::npos) << s.reason;
  EXPECT_EQ(models(kb), before);
}

TEST_F(DialogueManagerTest, UnsafeRulesAreRefusedAndChangeNothingWhileASecondDefinitionIsFine) {
  auto m = manager();
  const auto before = models(kb);
  const Status unsafe =
      status(m.handle(act(Performative::Inform, Program{"p(X) :- not cup(X).", false}),
                      peerOf(human, PeerRole::Human)));
  EXPECT_FALSE(unsafe.accepted);
  EXPECT_NE(unsafe.reason.find("unsafe"), std::string::npos) << unsafe.reason;
  const Status redefined =
      status(m.handle(act(Performative::Inform, Program{"movable(c1) :- room(kitchen).", false}),
                      peerOf(human, PeerRole::Human)));
  // movable(c1) is defined in base too: clingo's module property forbids that in a later step,
  // the knowledge base grounds the live program in one step instead.
  EXPECT_TRUE(redefined.accepted) << redefined.reason;
  EXPECT_TRUE(holds(kb, "movable(c1)"));
  EXPECT_NE(models(kb), before);
  EXPECT_EQ(m.taught().size(), 1u);
}

TEST_F(DialogueManagerTest, AccessControlRefusesWithAReason) {
  auto m = manager();
  const Status fromStranger =
      status(m.handle(act(Performative::Inform, Program{"owner(c1, mallory).", false}),
                      peerOf(stranger, PeerRole::Human)));
  EXPECT_FALSE(fromStranger.accepted);
  EXPECT_EQ(fromStranger.reason, "mallory may not teach this agent");

  const Status notShared = status(m.handle(act(Performative::Inform, Program{"broken(c1).", false}),
                                           peerOf(teammate, PeerRole::Teammate)));
  EXPECT_FALSE(notShared.accepted);
  EXPECT_NE(notShared.reason.find("may not share broken/1"), std::string::npos) << notShared.reason;

  const Status shared =
      status(m.handle(act(Performative::Inform, Program{"at(c1, kitchen).", false}),
                      peerOf(teammate, PeerRole::Teammate)));
  EXPECT_TRUE(shared.accepted) << shared.reason;
  EXPECT_TRUE(holds(kb, "at(c1,kitchen)"));

  const Status command = status(
      m.handle(act(Performative::Command, Task{"bring", {}}), peerOf(stranger, PeerRole::Human)));
  EXPECT_FALSE(command.accepted);
  EXPECT_EQ(tasks.size(), 0u);
}

TEST_F(DialogueManagerTest, WhatIsNotRulesCannotBeTaught) {
  auto m = manager();
  for (const char* text : {"#program other. q.", "#external e.", "#const n = 3.", "#show cup/1."}) {
    const Status s = status(
        m.handle(act(Performative::Inform, Program{text, false}), peerOf(human, PeerRole::Human)));
    EXPECT_FALSE(s.accepted) << text;
    EXPECT_NE(s.reason.find("cannot be taught"), std::string::npos) << s.reason;
  }
}

TEST_F(DialogueManagerTest, AnInconsistentRuleIsRefusedUnlessAnExceptionOverridesTaughtKnowledge) {
  auto m = manager();
  ASSERT_TRUE(status(m.handle(act(Performative::Inform, Program{"clean(c1).", false}),
                              peerOf(human, PeerRole::Human)))
                  .accepted);
  const auto before = models(kb);
  const Status conflict =
      status(m.handle(act(Performative::Inform, Program{":- clean(c1), cup(c1).", false}),
                      peerOf(human, PeerRole::Human)));
  EXPECT_FALSE(conflict.accepted);
  EXPECT_NE(conflict.reason.find("inconsistent"), std::string::npos) << conflict.reason;
  EXPECT_EQ(models(kb), before);

  const Status exception =
      status(m.handle(act(Performative::Inform, Program{":- clean(c1), cup(c1).", true}),
                      peerOf(human, PeerRole::Human)));
  EXPECT_TRUE(exception.accepted) << exception.reason;
  EXPECT_NE(exception.reason.find("overriding informed(1,"), std::string::npos) << exception.reason;
  EXPECT_FALSE(holds(kb, "clean(c1)"));
  EXPECT_EQ(m.taught().size(), 1u);

  const Status hopeless = status(m.handle(act(Performative::Inform, Program{":- cup(c2).", true}),
                                          peerOf(human, PeerRole::Human)));
  EXPECT_FALSE(hopeless.accepted) << "cup(c2) was not taught: nothing to override";
}

TEST_F(DialogueManagerTest, QueriesAreAnsweredWithAnInformOfTheMatches) {
  auto m = manager();
  const Peer mate = peerOf(teammate, PeerRole::Teammate);
  const SpeechAct filter = act(Performative::Query, FilterRequest{"cup(wildcard)"});
  const SpeechAct reply = m.handle(filter, mate);
  ASSERT_TRUE(std::holds_alternative<Answer>(reply.content));
  const Answer answer = std::get<Answer>(reply.content);
  EXPECT_EQ(answer.inAll, (std::vector<std::string>{"cup(c1)", "cup(c2)"}));
  EXPECT_EQ(answer.models, 2u);  // with and without `open`
  EXPECT_EQ(reply.answers, filter.id);

  const Answer movable = std::get<Answer>(
      m.handle(act(Performative::Query, FilterRequest{"movable(wildcard)"}), mate).content);
  EXPECT_TRUE(movable.inAll.empty());
  EXPECT_EQ(movable.inSome, (std::vector<std::string>{"movable(c1)", "movable(c2)"}));

  const Answer extended = std::get<Answer>(
      m.handle(act(Performative::Query, ExtensionRequest{"mug(X) :- cup(X).", "mug(wildcard)"}),
               mate)
          .content);
  EXPECT_EQ(extended.inAll, (std::vector<std::string>{"mug(c1)", "mug(c2)"}));
  EXPECT_FALSE(holds(kb, "mug(c1)")) << "an extension query leaves nothing behind";

  const Status bad = status(m.handle(act(Performative::Query, FilterRequest{"cup(("}), mate));
  EXPECT_FALSE(bad.accepted);
}

TEST_F(DialogueManagerTest, ACommandGoesToTheTaskQueue) {
  auto m = manager();
  clock.advance(std::chrono::seconds(3));
  const SpeechAct request =
      act(Performative::Command, Task{"bring", {{"colour", "red"}, {"to", "c12"}}});
  const Status s = status(m.handle(request, peerOf(human, PeerRole::Human)));
  EXPECT_TRUE(s.accepted);
  EXPECT_EQ(s.reason, "queued as task 1");
  const auto task = tasks.tryPop();
  ASSERT_TRUE(task.has_value());
  EXPECT_EQ(task->task.name, "bring");
  EXPECT_EQ(task->task.parameters.at(0).second, "red");
  EXPECT_EQ(task->from, human.id);
  EXPECT_EQ(task->actId, request.id);
  EXPECT_EQ(task->received, TimePoint{} + std::chrono::seconds(3));
}

TEST_F(DialogueManagerTest, TaughtKnowledgeSurvivesARestart) {
  const auto journal = std::filesystem::temp_directory_path() /
                       ("knowteam-dialogue-restart-" + std::to_string(::getpid()) + ".journal");
  std::filesystem::remove(journal);
  {
    kb::KnowledgeBaseOptions options;
    options.journal = journal;
    kb::KnowledgeBase robotKb(options);
    robotKb.add("base", {}, "cup(c1).");
    robotKb.ground("base");
    DialogueManager m(robot, robotKb, policy, tasks, clock);
    ASSERT_TRUE(
        status(m.handle(act(Performative::Inform, Program{"graspable(X) :- cup(X).", false}),
                        peerOf(human, PeerRole::Human)))
            .accepted);
  }
  kb::KnowledgeBaseOptions options;
  options.journal = journal;
  kb::KnowledgeBase reopened(options);
  DialogueManager m(robot, reopened, policy, tasks, clock);
  EXPECT_TRUE(holds(reopened, "graspable(c1)"));
  EXPECT_EQ(m.taught().size(), 1u);
  std::filesystem::remove(journal);
}

TEST_F(DialogueManagerTest, ATeammatesConstraintOverAPrivatePredicateIsRefusedAndChangesNothing) {
  auto m = manager();
  const auto before = models(kb);
  const Status s = status(m.handle(act(Performative::Inform, Program{":- open.", false}),
                                   peerOf(teammate, PeerRole::Teammate)));
  EXPECT_FALSE(s.accepted);
  EXPECT_NE(s.reason.find("teammate donatello may not share open/0 (in the constraint at inform "),
            std::string::npos)
      << s.reason;
  EXPECT_NE(s.reason.find(" from donatello:1:1; shared predicates: at/2)"), std::string::npos)
      << s.reason;
  EXPECT_EQ(models(kb), before);
  EXPECT_TRUE(m.taught().empty());
}

TEST_F(DialogueManagerTest, ARuleTaughtBeforeAFactAppliesToItAndAContradictionIsRefused) {
  auto m = manager();
  const Peer alice = peerOf(human, PeerRole::Human);
  ASSERT_TRUE(
      status(m.handle(act(Performative::Inform, Program{"graspable(X) :- cup(X).", false}), alice))
          .accepted);
  ASSERT_TRUE(
      status(m.handle(act(Performative::Inform, Program{"cup(c3).", false}), alice)).accepted);
  EXPECT_TRUE(holds(kb, "graspable(c3)"));

  ASSERT_TRUE(status(m.handle(act(Performative::Inform, Program{":- broken(m1).", false}), alice))
                  .accepted);
  const auto before = models(kb);
  const Status broken =
      status(m.handle(act(Performative::Inform, Program{"broken(m1).", false}), alice));
  EXPECT_FALSE(broken.accepted) << "the constraint taught first sees the fact taught later";
  EXPECT_NE(broken.reason.find("inconsistent"), std::string::npos) << broken.reason;
  EXPECT_EQ(models(kb), before);
  EXPECT_EQ(m.taught().size(), 3u);
}

TEST_F(DialogueManagerTest, AnExceptionFromATeammateSwitchesOffOnlyItsOwnInforms) {
  auto m = manager();
  const Peer alice = peerOf(human, PeerRole::Human);
  const Peer mate = peerOf(teammate, PeerRole::Teammate);
  ASSERT_TRUE(status(m.handle(act(Performative::Inform, Program{":- at(c1, hall).", false}), alice))
                  .accepted);
  const Status overAlice =
      status(m.handle(act(Performative::Inform, Program{"at(c1, hall).", true}), mate));
  EXPECT_FALSE(overAlice.accepted) << "a teammate may not switch off its teacher's knowledge";
  EXPECT_EQ(m.taught().size(), 1u);

  ASSERT_TRUE(status(m.handle(act(Performative::Inform, Program{":- at(c2, hall).", false}), mate))
                  .accepted);
  const Status overOwn =
      status(m.handle(act(Performative::Inform, Program{"at(c2, hall).", true}), mate));
  EXPECT_TRUE(overOwn.accepted) << overOwn.reason;
  EXPECT_TRUE(holds(kb, "at(c2,hall)"));
  EXPECT_EQ(m.taught().size(), 2u);  // alice's constraint and the exception
}

TEST_F(DialogueManagerTest, AnInformResentAfterARestartGetsItsOriginalReplyAndIsTaughtOnce) {
  const auto journal = std::filesystem::temp_directory_path() /
                       ("knowteam-dialogue-resend-" + std::to_string(::getpid()) + ".journal");
  std::filesystem::remove(journal);
  const Peer alice = peerOf(human, PeerRole::Human);
  const SpeechAct clean = act(Performative::Inform, Program{"clean(c1).", false});
  const SpeechAct exception = act(Performative::Inform, Program{":- clean(c1).", true});
  Status first;
  {
    kb::KnowledgeBaseOptions options;
    options.journal = journal;
    kb::KnowledgeBase robotKb(options);
    DialogueManager m(robot, robotKb, policy, tasks, clock);
    ASSERT_TRUE(status(m.handle(clean, alice)).accepted);
    first = status(m.handle(exception, alice));
    ASSERT_TRUE(first.accepted) << first.reason;
  }
  kb::KnowledgeBaseOptions options;
  options.journal = journal;
  kb::KnowledgeBase reopened(options);
  DialogueManager m(robot, reopened, policy, tasks, clock);
  const Status again = status(m.handle(exception, alice));
  EXPECT_EQ(again.accepted, first.accepted);
  EXPECT_EQ(again.reason, first.reason);
  EXPECT_NE(again.reason.find("overriding"), std::string::npos) << again.reason;
  EXPECT_EQ(reopened.lessons().size(), 1u);
  EXPECT_FALSE(holds(reopened, "clean(c1)"));
  std::filesystem::remove(journal);
}

namespace {
// Resident memory of this process, in bytes.
std::size_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}
}  // namespace

TEST_F(DialogueManagerTest, AQueryOverItsGroundingBudgetIsRefusedAndOthersAreStillAnswered) {
  auto m = manager();
  const Peer mate = peerOf(teammate, PeerRole::Teammate);
  const auto before = models(kb);
  const auto memoryBefore = residentBytes();
  Status big;
  Answer other;
  // Two peers at once: the big query is stopped at its budget, the other one is answered.
  const SpeechAct bigQuery =
      act(Performative::Query, ExtensionRequest{"big(X,Y) :- X=1..1500, Y=1..1500.", "big(1,1)"});
  const SpeechAct cups = act(Performative::Query, FilterRequest{"cup(wildcard)"});
  std::thread asking([&] { big = status(m.handle(bigQuery, mate)); });
  other = std::get<Answer>(m.handle(cups, peerOf(human, PeerRole::Human)).content);
  asking.join();
  EXPECT_FALSE(big.accepted);
  EXPECT_NE(big.reason.find("budget"), std::string::npos) << big.reason;
  EXPECT_EQ(other.inAll, (std::vector<std::string>{"cup(c1)", "cup(c2)"}));
  EXPECT_EQ(models(kb), before);
  // Before budgets the query kept about 280 MB; what the refused grounding took is given back.
  // (The sanitizers' allocators keep what is freed, so there resident memory tells nothing.)
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  EXPECT_LT(residentBytes(), memoryBefore + 64 * 1024 * 1024);
#else
  (void)memoryBefore;
#endif
}

TEST_F(DialogueManagerTest, AnInformOverItsBudgetIsRefusedAndChangesNothing) {
  auto m = manager();
  const auto before = models(kb);
  const Status s = status(
      m.handle(act(Performative::Inform, Program{"big(X,Y) :- X=1..1500, Y=1..1500.", false}),
               peerOf(human, PeerRole::Human)));
  EXPECT_FALSE(s.accepted);
  EXPECT_NE(s.reason.find("budget"), std::string::npos) << s.reason;
  EXPECT_EQ(models(kb), before);
  EXPECT_TRUE(m.taught().empty());
}

TEST_F(DialogueManagerTest, AQueryOverItsSolvingTimeIsRefused) {
  DialogueManagerOptions options;
  options.query.solveTime = std::chrono::milliseconds(50);
  kb.add("many", {}, "{ bit(1..40) }.");  // 2^40 models: no filter query lists them in 50 ms
  kb.ground("many");
  DialogueManager m(robot, kb, policy, tasks, clock, options);
  const Status s = status(m.handle(act(Performative::Query, FilterRequest{"bit(wildcard)"}),
                                   peerOf(teammate, PeerRole::Teammate)));
  EXPECT_FALSE(s.accepted);
  EXPECT_NE(s.reason.find("takes longer than 50 ms"), std::string::npos) << s.reason;
}
