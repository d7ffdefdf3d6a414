// The robot agent's speech acts (libs/dialogue): Commands into its task queue, Informs taught into
// its knowledge base or shared by teammates, Queries to and from teammates.
#include "AgentFixture.hpp"

namespace knowteam::servicerobots::agent::test {
namespace {

class RobotDialogue : public AgentFixture {
 protected:
  TransportTask taskFromTheHumans() {
    const auto given = AgentFixture::taskFromTheHumans();
    EXPECT_TRUE(given);
    return given.value_or(TransportTask{});
  }
};

TEST_F(RobotDialogue, AHumansCommandIsQueuedAcknowledgedAndCompleted) {
  start({5, 5});
  tick();
  const TransportTask given = taskFromTheHumans();
  const auto ack = command(given);
  EXPECT_TRUE(ack.accepted) << ack.reason;
  EXPECT_EQ(ack.reason, "queued as task 1");
  EXPECT_EQ(robot->queuedTasks(), 1u);
  EXPECT_FALSE(robot->idle());
  tick();  // the robot takes it from its queue
  EXPECT_EQ(robot->queuedTasks(), 0u);
  ASSERT_TRUE(robot->task());
  EXPECT_EQ(robot->task()->id, given.id);
  EXPECT_EQ(robot->task()->colour, given.colour);
  EXPECT_EQ(robot->task()->destination, given.destination);
  ASSERT_TRUE(tickUntil([&] { return completed > 0; }, 3000))
      << "activity " << robot->activity() << " at " << toString(robot->worldModel().position());
  tick();
  EXPECT_TRUE(robot->idle());
}

TEST_F(RobotDialogue, CommandsFromStrangersAndMalformedTasksAreRefused) {
  start({5, 5});
  const auto stranger = command(task(CupColour::Red, {12, 5}), 7);
  EXPECT_FALSE(stranger.accepted);
  EXPECT_NE(stranger.reason.find("human7 may not command"), std::string::npos) << stranger.reason;
  dialogue::Task green = transportCommand(task(CupColour::Red, {12, 5}));
  for (auto& [key, value] : green.parameters)
    if (key == "colour")
      value = "green";
  const auto malformed =
      statusOf(say(humanPeer(0), dialogue::Performative::Command, dialogue::Content{green}));
  EXPECT_FALSE(malformed.accepted);
  EXPECT_NE(malformed.reason.find("colour 'green'"), std::string::npos) << malformed.reason;
  EXPECT_EQ(robot->queuedTasks(), 0u);
  EXPECT_TRUE(robot->idle());
}

TEST_F(RobotDialogue, ATaughtInformChangesTheSearchPriorities) {
  start({7, 6}, KnowledgeConfig::Human);
  EXPECT_EQ(robot->knowledge().priorities().size(), 1u);  // ConceptNet's kitchen
  const auto taught = teach("likely(storeroom, 500).");
  EXPECT_TRUE(taught.accepted) << taught.reason;
  EXPECT_EQ(robot->knowledge().priorities().at(RoomType::Storeroom), 500);
  EXPECT_EQ(robot->dialogueManager().taught().size(), 1u);
  // Text that does not parse is refused with clingo's message and changes nothing.
  const auto broken = teach("likely(kitchen 7");
  EXPECT_FALSE(broken.accepted);
  EXPECT_NE(broken.reason.find("inform"), std::string::npos) << broken.reason;
  EXPECT_EQ(robot->knowledge().priorities().size(), 2u);
}

TEST_F(RobotDialogue, AnUnauthorisedInformIsRefused) {
  start({7, 6}, KnowledgeConfig::Shared);
  const auto before = robot->knowledge().priorities();
  // Human 5 is no teacher of this robot.
  const auto human = teach("likely(kitchen, 900000).", 5);
  EXPECT_FALSE(human.accepted);
  EXPECT_NE(human.reason.find("human5 may not teach"), std::string::npos) << human.reason;
  // A teammate may share sightings, not teach rules.
  const auto teammate = statusOf(say(robotPeer(2), dialogue::Performative::Inform,
                                     dialogue::Program{"likely(kitchen, 900000).", false}));
  EXPECT_FALSE(teammate.accepted);
  EXPECT_NE(teammate.reason.find("may not share likely/2"), std::string::npos) << teammate.reason;
  // Nor may a stranger tell sightings.
  const auto sighting = statusOf(say(humanPeer(5), dialogue::Performative::Inform,
                                     dialogue::Program{"cupAt(1001,blue,8,2).", false}));
  EXPECT_FALSE(sighting.accepted);
  EXPECT_FALSE(robot->worldModel().cup(1001));
  EXPECT_EQ(robot->knowledge().priorities(), before);
  EXPECT_TRUE(robot->dialogueManager().taught().empty());
  EXPECT_EQ(robot->teachingErrors(), 3u);
}

TEST_F(RobotDialogue, AFreshOwnPerceptionWinsOverATeammatesSighting) {
  start({2, 3}, KnowledgeConfig::Shared);  // in the kitchen, the red cup (2,2) in sight
  tick();
  ASSERT_TRUE(robot->worldModel().cup(1000));
  // Told in the same tick as it sees the cup itself: its own perception wins.
  EXPECT_TRUE(statusOf(say(robotPeer(2), dialogue::Performative::Inform,
                           dialogue::Program{"cupAt(1000,red,3,3).", false}))
                  .accepted);
  EXPECT_EQ(robot->worldModel().cup(1000)->cell, (Cell{2, 2}));
  EXPECT_FALSE(robot->worldModel().cup(1000)->told);
  // Told later than it saw it: the teammate's sighting is the freshest.
  for (int i = 0; i < 3; ++i)
    tick();
  say(robotPeer(2), dialogue::Performative::Inform,
      dialogue::Program{"cupAt(1001,blue,9,1).", false});
  ASSERT_TRUE(robot->worldModel().cup(1001));
  EXPECT_TRUE(robot->worldModel().cup(1001)->told);
  bool fromTeammate = false;
  for (const auto& b : robot->beliefs().current(robot->timeOfTick(sim->ticks())))
    fromTeammate = fromTeammate || (b.source == robotAgentId(2) && !b.perceived);
  EXPECT_TRUE(fromTeammate);
}

// Robot 1 asks its teammate where it last saw a blue cup; robot 2 in the office has seen it.
TEST_F(RobotDialogue, ATeammateAnswersWhereItLastSawACupOfAColour) {
  start({1, 6}, KnowledgeConfig::Shared);
  RobotAgentOptions o2;
  o2.robotId = 2;
  o2.config = KnowledgeConfig::Shared;
  o2.teammates = {1};
  RobotAgent robot2(sim->world().map(), *plans, clock, o2);
  sim->submit({2, 0, SpawnRobot{Cell{8, 3}}});
  tick();
  for (const auto& p : sim->perceptions())
    if (p.agentId == 2)
      robot2.step(sim->ticks(), p);
  ASSERT_TRUE(robot2.worldModel().cup(1001));
  robot2.takeOutbox();  // its Informs of what it saw are not delivered: the Query must find it
  // Robot 1's own teammates list names robot 2 (the fixture made it alone): give it one anew.
  RobotAgentOptions o1;
  o1.robotId = 1;
  o1.config = KnowledgeConfig::Shared;
  o1.teammates = {2};
  robot = std::make_unique<RobotAgent>(sim->world().map(), *plans, clock, o1);
  tick();
  robot->assign(task(CupColour::Blue, {1, 5}));
  // Search begins: nothing blue known, so it asks.
  std::vector<dialogue::SpeechAct> outbox;
  const dialogue::SpeechAct* query = nullptr;
  for (int i = 0; i < 5 && !query; ++i) {
    tick();
    for (auto& a : robot->takeOutbox())
      outbox.push_back(std::move(a));
    for (const auto& a : outbox)
      if (a.performative == dialogue::Performative::Query)
        query = &a;
  }
  ASSERT_NE(query, nullptr);
  EXPECT_EQ(query->receivers, std::vector<AgentId>{robotAgentId(2)});
  EXPECT_EQ(std::get<dialogue::FilterRequest>(query->content).templates,
            sightingQuery(CupColour::Blue));
  auto answer = robot2.receive(dialogue::decode(dialogue::encode(*query)), robotPeer(1));
  ASSERT_TRUE(answer);
  const auto* a = std::get_if<dialogue::Answer>(&answer->content);
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->inAll.size(), 1u);
  EXPECT_EQ(a->inAll[0].rfind("seen(1001,blue,8,2,", 0), 0u) << a->inAll[0];
  EXPECT_FALSE(robot->worldModel().cup(1001));
  EXPECT_FALSE(robot->receive(dialogue::decode(dialogue::encode(*answer)), robotPeer(2)));
  ASSERT_TRUE(robot->worldModel().cup(1001));
  EXPECT_TRUE(robot->worldModel().cup(1001)->told);
  tick();
  EXPECT_EQ(robot->targetCup(), std::optional<int>(1001));
}

}  // namespace
}  // namespace knowteam::servicerobots::agent::test
