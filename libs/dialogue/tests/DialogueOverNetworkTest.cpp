// Two and three agents talking over the middleware: real ZeroMQ sockets on loopback, sealed acts.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "DialogueTestSupport.hpp"
#include "knowteam/core/SystemClock.hpp"
#include "knowteam/dialogue/DialogueAgent.hpp"

using namespace knowteam;
using namespace knowteam::dialogue;
using namespace knowteam::dialogue::test;
using namespace std::chrono_literals;

namespace {

// A robot with a knowledge base, and the human teacher who talks to it.
struct Team {
  Team()
      : aliceId(Identity::generate("alice")),
        robotId(Identity::generate("leonardo")),
        mateId(Identity::generate("donatello")),
        strangerId(Identity::generate("mallory")) {
    policy.teachers = {aliceId.id};
    policy.sharedPredicates = {"at/2"};
    kb.add("base", {}, "cup(c1). cup(c2).");
    kb.ground("base");
    manager.emplace(robotId.id, kb, policy, tasks, clock);

    Directory robotKnows;
    robotKnows.add(peerOf(aliceId, PeerRole::Human));
    robotKnows.add(peerOf(mateId, PeerRole::Teammate));
    Directory aliceKnows;
    aliceKnows.add(peerOf(robotId, PeerRole::Teammate));
    Directory mateKnows;
    mateKnows.add(peerOf(robotId, PeerRole::Teammate));
    Directory strangerKnows;
    strangerKnows.add(peerOf(robotId, PeerRole::Teammate));

    robot.emplace(context, robotId, robotKnows, clock, &*manager);
    alice.emplace(context, aliceId, aliceKnows, clock);
    mate.emplace(context, mateId, mateKnows, clock);
    stranger.emplace(context, strangerId, strangerKnows, clock);
    const std::string robotAt = robot->bind("tcp://127.0.0.1:*");
    for (auto* human : {&*alice, &*mate, &*stranger}) {
      const std::string at = human->bind("tcp://127.0.0.1:*");
      robot->connect(at);
      human->connect(robotAt);
    }
    for (auto* a : {&*robot, &*alice, &*mate, &*stranger}) {
      a->start();
    }
    // PUB/SUB subscriptions reach the publisher asynchronously: ask until one round trip worked
    // (bounded: 100 tries of at most 100 ms each).
    for (auto* a : {&*alice, &*mate}) {
      bool through = false;
      for (int attempt = 0; attempt < 100 && !through; ++attempt) {
        try {
          a->request(robotId.id, Performative::Query, FilterRequest{"cup(c1)"}, 100ms).get();
          through = true;
        } catch (const DialogueTimeout&) {
        }
      }
      EXPECT_TRUE(through) << a->identity().name << " never reached the robot";
    }
  }

  Status ask(DialogueAgent& who, Performative p, Content c) {
    const SpeechAct reply = who.request(robotId.id, p, std::move(c), 10s).get();
    const auto* s = std::get_if<Status>(&reply.content);
    return s ? *s : Status{false, "no status"};
  }

  SystemClock clock;
  net::Context context;
  Identity aliceId, robotId, mateId, strangerId;
  AccessPolicy policy;
  kb::KnowledgeBase kb;
  TaskQueue tasks;
  std::optional<DialogueManager> manager;
  std::optional<DialogueAgent> robot, alice, mate, stranger;
};

}  // namespace

TEST(DialogueOverNetwork, InformThenQuery) {
  Team team;
  const Status taught =
      team.ask(*team.alice, Performative::Inform, Program{"graspable(X) :- cup(X).", false});
  EXPECT_TRUE(taught.accepted) << taught.reason;
  EXPECT_TRUE(holds(team.kb, "graspable(c1)"));

  const SpeechAct reply =
      team.mate
          ->request(team.robotId.id, Performative::Query, FilterRequest{"graspable(wildcard)"}, 10s)
          .get();
  ASSERT_TRUE(std::holds_alternative<Answer>(reply.content));
  EXPECT_EQ(std::get<Answer>(reply.content).inAll,
            (std::vector<std::string>{"graspable(c1)", "graspable(c2)"}));
  EXPECT_EQ(reply.sender, team.robotId.id);
}

TEST(DialogueOverNetwork, SyntaxErrorsAndUnauthorisedInformsAreRefused) {
  Team team;
  const auto before = models(team.kb);
  const Status syntax =
      team.ask(*team.alice, Performative::Inform, Program{"graspable(X :- cup(X).", false});
  EXPECT_FALSE(syntax.accepted);
  EXPECT_NE(syntax.reason.find("syntax error"), std::string::npos) << syntax.reason;

  const Status teammate = team.ask(*team.mate, Performative::Inform, Program{"broken(c1).", false});
  EXPECT_FALSE(teammate.accepted);
  EXPECT_NE(teammate.reason.find("may not share broken/1"), std::string::npos) << teammate.reason;
  EXPECT_EQ(models(team.kb), before);
}

TEST(DialogueOverNetwork, ActsFromUnknownKeysAreDroppedUnanswered) {
  Team team;
  const auto before = models(team.kb);
  // The robot does not know mallory's key: it cannot open a dialogue with her, so she times out.
  auto future = team.stranger->request(team.robotId.id, Performative::Inform,
                                       Program{"owner(c1, mallory).", false}, 300ms);
  EXPECT_THROW(future.get(), DialogueTimeout);
  EXPECT_GE(team.robot->dropped(), 1u);
  EXPECT_EQ(models(team.kb), before);
}

TEST(DialogueOverNetwork, ConcurrentDialoguesKeepTheirAnswersApart) {
  Team team;
  std::vector<std::future<SpeechAct>> futures;
  for (int i = 0; i < 20; ++i) {
    const std::string templates = i % 2 == 0 ? "cup(c1)" : "cup(c2)";
    futures.push_back(
        team.mate->request(team.robotId.id, Performative::Query, FilterRequest{templates}, 10s));
  }
  for (int i = 0; i < 20; ++i) {
    const SpeechAct reply = futures[static_cast<std::size_t>(i)].get();
    ASSERT_TRUE(std::holds_alternative<Answer>(reply.content));
    EXPECT_EQ(std::get<Answer>(reply.content).inAll,
              std::vector<std::string>{i % 2 == 0 ? "cup(c1)" : "cup(c2)"})
        << "dialogue " << i;
  }
}

TEST(DialogueOverNetwork, ACommandReachesTheTaskQueue) {
  Team team;
  const Status s = team.ask(*team.alice, Performative::Command, Task{"bring", {{"colour", "red"}}});
  EXPECT_TRUE(s.accepted) << s.reason;
  const auto task = team.tasks.tryPop();
  ASSERT_TRUE(task.has_value());
  EXPECT_EQ(task->task.name, "bring");
  EXPECT_EQ(task->from, team.aliceId.id);
}

TEST(DialogueOverNetwork, AskingTheTeamMergesAnswersWithProvenance) {
  Team team;
  ASSERT_TRUE(
      team.ask(*team.mate, Performative::Inform, Program{"at(c1, kitchen).", false}).accepted);
  // The robot's teammate asks the robot (its only teammate) where cups are.
  BeliefStore beliefs(std::chrono::minutes(1));
  EXPECT_EQ(team.mate->askTeam("at(wildcard, wildcard)", beliefs, 10s), 1u);
  const auto now = team.clock.now();
  auto current = beliefs.current(now);
  ASSERT_EQ(current.size(), 1u);
  EXPECT_EQ(current[0].literal.to_string(), "at(c1,kitchen)");
  EXPECT_EQ(current[0].source, team.robotId.id);
  EXPECT_FALSE(current[0].perceived);
  // A fresh perception of the same cup elsewhere wins over the answer.
  beliefs.perceive(Clingo::parse_term("at(c1,office)"), team.mateId.id, now + 1s);
  current = beliefs.current(now + 1s);
  ASSERT_EQ(current.size(), 1u);
  EXPECT_EQ(current[0].literal.to_string(), "at(c1,office)");
  EXPECT_TRUE(current[0].perceived);
}

TEST(DialogueOverNetwork, ConsoleRequestsAreRefusedWithTheReason) {
  Team team;
  const auto before = models(team.kb);
  // The robot serves no console (DialogueAgent::serveConsole): its teacher hears why.
  const SpeechAct refused = team.alice->requestReliably(
      team.robotId.id, Performative::Command,
      ConsoleRequest{ConsoleOp::Run, "add base owner(c1, alice)."}, 10s, 100ms);
  ASSERT_TRUE(std::holds_alternative<ConsoleReply>(refused.content));
  EXPECT_FALSE(std::get<ConsoleReply>(refused.content).ok);
  EXPECT_NE(std::get<ConsoleReply>(refused.content).error.find("serves no knowledge-base console"),
            std::string::npos);
  // A key the robot does not know gets a refusal too (sealed for that key), unlike other acts.
  const SpeechAct stranger = team.stranger->requestReliably(
      team.robotId.id, Performative::Command, ConsoleRequest{ConsoleOp::State, ""}, 10s, 100ms);
  ASSERT_TRUE(std::holds_alternative<ConsoleReply>(stranger.content));
  EXPECT_NE(std::get<ConsoleReply>(stranger.content).error.find("is not known to leonardo"),
            std::string::npos)
      << std::get<ConsoleReply>(stranger.content).error;
  EXPECT_EQ(models(team.kb), before);
}
