// Replays, floods and resends against a robot over the middleware: real ZeroMQ sockets on
// loopback, sealed acts. The test plays the robot's peers with raw sockets of its own, so that it
// can publish the very bytes of an act again and overhear every reply the robot sends.
#include <capnp/message.h>
#include <capnp/serialize.h>
#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <unistd.h>
#include <vector>

#include "DialogueTestSupport.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/core/SystemClock.hpp"
#include "knowteam/dialogue/DialogueAgent.hpp"
#include "knowteam/dialogue/Sealer.hpp"

using namespace knowteam;
using namespace knowteam::dialogue;
using namespace knowteam::dialogue::test;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

constexpr auto kPatience = 20s;  // bound of every wait for something that is due to happen

std::string topicOf(AgentId id) {
  return "act/" + id.toString();
}

// A sealed act as it went over the wire, to be published again unchanged (same nonce, same box).
class SealedBytes {
 public:
  SealedBytes(const SpeechAct& act, const Identity& sender, const std::string& receiverKey) {
    capnp::MallocMessageBuilder message;
    seal(act, sender, receiverKey, message);
    words_ = capnp::messageToFlatArray(message);
  }
  void publishOn(net::Publisher& publisher, AgentId receiver) const {
    capnp::FlatArrayMessageReader reader(words_.asPtr());
    capnp::MallocMessageBuilder copy;
    copy.setRoot(reader.getRoot<schema::SealedAct>());
    publisher.publish<schema::SealedAct>(topicOf(receiver), copy);
  }

 private:
  kj::Array<capnp::word> words_;
};

// Everything the robot says to the peers the test plays, opened with their identities.
class Overhearing {
 public:
  Overhearing(net::Context& context, std::vector<Identity> peers, const std::string& robotOutbox)
      : peers_(std::move(peers)), subscriber_(context) {
    for (const auto& peer : peers_) {
      subscriber_.subscribe(topicOf(peer.id));
    }
    subscriber_.on<schema::SealedAct>([this](const net::MessageInfo& info,
                                             schema::SealedAct::Reader sealed) {
      for (const auto& peer : peers_) {
        if (info.topic == topicOf(peer.id)) {
          try {
            heard(open(sealed, peer).act);
          } catch (const Error& e) {
            ADD_FAILURE() << "the robot sent what " << peer.name << " cannot open: " << e.what();
          }
        }
      }
    });
    subscriber_.connect(robotOutbox);
    subscriber_.start();
  }
  ~Overhearing() { subscriber_.stop(); }

  // The replies to act `id` once there are at least `n` (waiting at most `patience`).
  std::vector<SpeechAct> repliesTo(std::uint64_t id, std::size_t n = 1,
                                   Duration patience = kPatience) {
    std::unique_lock lock(mutex_);
    std::vector<SpeechAct> found;
    changed_.wait_for(lock, patience, [&] {
      found.clear();
      for (const auto& act : acts_) {
        if (act.answers == id) {
          found.push_back(act);
        }
      }
      return found.size() >= n;
    });
    return found;
  }

 private:
  void heard(SpeechAct act) {
    std::lock_guard lock(mutex_);
    acts_.push_back(std::move(act));
    changed_.notify_all();
  }

  std::vector<Identity> peers_;
  net::Subscriber subscriber_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<SpeechAct> acts_;
};

// A robot with a knowledge base and a task queue, listening to `wire`.
struct Robot {
  Robot(net::Context& context, const Identity& self, const Directory& peers,
        const AccessPolicy& policy, Clock& clock, DialogueAgentOptions options) {
    kb.add("base", {}, "cup(c1). cup(c2).");
    kb.ground("base");
    manager.emplace(self.id, kb, policy, tasks, clock);
    agent.emplace(context, self, peers, clock, &*manager, std::move(options));
    outbox = agent->bind("tcp://127.0.0.1:*");
  }
  ~Robot() { agent->stop(); }

  kb::KnowledgeBase kb;
  TaskQueue tasks;
  std::optional<DialogueManager> manager;
  std::optional<DialogueAgent> agent;
  std::string outbox;
};

// The robot leonardo and the peers the test plays: alice (its teacher), donatello (a teammate)
// and a probe (a teammate that checks the links are up). Their acts go out on one publisher.
class Stage {
 public:
  Stage()
      : alice(Identity::generate("alice")),
        mate(Identity::generate("donatello")),
        probe(Identity::generate("probe")),
        robotId(Identity::generate("leonardo")),
        wire(context) {
    wireAt = wire.bind("tcp://127.0.0.1:*");
    policy.teachers = {alice.id};
    policy.sharedPredicates = {"at/2"};
    peers.add(peerOf(alice, PeerRole::Human));
    peers.add(peerOf(mate, PeerRole::Teammate));
    peers.add(peerOf(probe, PeerRole::Teammate));
    dir = fs::temp_directory_path() /
          ("dialogue-admission-" + std::to_string(::getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Stage() {
    stopRobot();
    fs::remove_all(dir);
  }

  // The robot's options: the wall clock is the test's; the rest as given.
  DialogueAgentOptions options() {
    DialogueAgentOptions o;
    o.wallClock = [this] { return now(); };
    o.admission.syncActLog = false;  // tests do not simulate power cuts at the disk level
    return o;
  }
  void startRobot(DialogueAgentOptions o, Clock* clock = nullptr) {
    robot.emplace(context, robotId, peers, policy, clock ? *clock : systemClock, std::move(o));
    robot->agent->connect(wireAt);
    robot->agent->start();
    hear.emplace(context, std::vector<Identity>{alice, mate, probe}, robot->outbox);
    // PUB/SUB subscriptions arrive asynchronously: the probe asks until it hears back.
    const SpeechAct hello = act(probe, Performative::Query, FilterRequest{"cup(c1)"});
    ASSERT_TRUE(exchange(hello, probe)) << "the links to the robot never came up";
  }
  void stopRobot() {
    hear.reset();
    robot.reset();
  }

  std::int64_t now() const { return wallClockNs() + wallOffset.load(); }
  SpeechAct act(const Identity& from, Performative performative, Content content) {
    SpeechAct a;
    a.id = ++lastId;
    a.sender = from.id;
    a.receivers = {robotId.id};
    a.performative = performative;
    a.timeNs = now();
    a.content = std::move(content);
    return a;
  }
  SealedBytes sealed(const SpeechAct& a, const Identity& from) const {
    return SealedBytes(a, from, robotId.keys.publicKey);
  }
  void publish(const SealedBytes& bytes) { bytes.publishOn(wire, robotId.id); }
  // Publishes the act (again every 100 ms, bounded) until the robot's reply to it is overheard.
  std::optional<SpeechAct> exchange(const SpeechAct& a, const Identity& from) {
    const SealedBytes bytes = sealed(a, from);
    for (int attempt = 0; attempt < 200; ++attempt) {
      publish(bytes);
      const auto replies = hear->repliesTo(a.id, 1, 100ms);
      if (!replies.empty()) {
        return replies.front();
      }
    }
    return std::nullopt;
  }
  // Publishes the act's bytes once more and waits for the reply to that; returns every reply to
  // the act so far.
  std::vector<SpeechAct> replay(const SpeechAct& a, const Identity& from) {
    const std::size_t before = hear->repliesTo(a.id, 0, 0ms).size();
    publish(sealed(a, from));
    return hear->repliesTo(a.id, before + 1);
  }

  Identity alice, mate, probe, robotId;
  AccessPolicy policy;
  Directory peers;
  SystemClock systemClock;
  net::Context context;
  net::Publisher wire;
  std::string wireAt;
  fs::path dir;
  std::atomic<std::int64_t> wallOffset{0};
  std::uint64_t lastId = 1000;
  std::optional<Robot> robot;
  std::optional<Overhearing> hear;
};

std::string statusOf(const SpeechAct& reply) {
  const auto* s = std::get_if<Status>(&reply.content);
  return s == nullptr ? "no status" : (s->accepted ? "accepted: " : "refused: ") + s->reason;
}

}  // namespace

TEST(AdmissionOverNetwork, AReplayedCommandGetsItsOriginalReplyAndIsNotCarriedOutAgain) {
  Stage stage;
  stage.startRobot(stage.options());
  const SpeechAct command =
      stage.act(stage.alice, Performative::Command, Task{"bring", {{"colour", "red"}}});
  const auto first = stage.exchange(command, stage.alice);
  ASSERT_TRUE(first);
  EXPECT_EQ(statusOf(*first), "accepted: queued as task 1");
  const auto duplicatesBefore = stage.robot->agent->duplicatesAnswered();

  const auto replies = stage.replay(command, stage.alice);  // the very bytes, again
  ASSERT_GE(replies.size(), 2u);
  for (const auto& reply : replies) {
    EXPECT_EQ(encode(reply), encode(*first)) << "the same reply, the same reply id";
  }
  EXPECT_GT(stage.robot->agent->duplicatesAnswered(), duplicatesBefore);
  EXPECT_EQ(stage.robot->tasks.size(), 1u);
}

TEST(AdmissionOverNetwork, AReplayAfterARestartIsNotCarriedOutAgain) {
  Stage stage;
  auto options = stage.options();
  options.admission.actLog = stage.dir / "leonardo.acts";
  stage.startRobot(options);
  const SpeechAct command = stage.act(stage.alice, Performative::Command, Task{"bring", {}});
  const SpeechAct inform =
      stage.act(stage.alice, Performative::Inform, Program{"owner(c1, alice).", false});
  const auto commanded = stage.exchange(command, stage.alice);
  const auto informed = stage.exchange(inform, stage.alice);
  ASSERT_TRUE(commanded && informed);
  EXPECT_EQ(statusOf(*commanded), "accepted: queued as task 1");
  EXPECT_EQ(statusOf(*informed).rfind("accepted", 0), 0u) << statusOf(*informed);

  stage.stopRobot();
  // The same act log; a knowledge base without a journal, so a replayed Inform that was carried
  // out again would show in it.
  stage.startRobot(options);
  const auto commandedAgain = stage.exchange(command, stage.alice);
  const auto informedAgain = stage.exchange(inform, stage.alice);
  ASSERT_TRUE(commandedAgain && informedAgain);
  EXPECT_EQ(encode(*commandedAgain), encode(*commanded));
  EXPECT_EQ(encode(*informedAgain), encode(*informed));
  EXPECT_EQ(stage.robot->tasks.size(), 0u);
  EXPECT_FALSE(holds(stage.robot->kb, "owner(c1,alice)"));
  EXPECT_GE(stage.robot->agent->duplicatesAnswered(), 2u);
}

TEST(AdmissionOverNetwork, AReplayOutsideTheWindowIsDroppedCountedAndUnanswered) {
  Stage stage;
  stage.startRobot(stage.options());
  const SpeechAct command = stage.act(stage.alice, Performative::Command, Task{"bring", {}});
  ASSERT_TRUE(stage.exchange(command, stage.alice));
  ASSERT_EQ(stage.robot->tasks.size(), 1u);

  stage.wallOffset = std::chrono::nanoseconds(11min).count();  // past the 10 min window
  const auto staleBefore = stage.robot->agent->staleDropped();
  const auto repliesBefore = stage.hear->repliesTo(command.id, 0, 0ms).size();
  stage.publish(stage.sealed(command, stage.alice));
  // A fresh act published after it on the same link is answered after it: once its reply is
  // overheard, a reply to the replay would have been too.
  const SpeechAct after = stage.act(stage.alice, Performative::Query, FilterRequest{"cup(c1)"});
  stage.publish(stage.sealed(after, stage.alice));
  ASSERT_EQ(stage.hear->repliesTo(after.id).size(), 1u);
  EXPECT_EQ(stage.robot->agent->staleDropped(), staleBefore + 1);
  EXPECT_EQ(stage.hear->repliesTo(command.id, 0, 0ms).size(), repliesBefore) << "no new reply";
  EXPECT_EQ(stage.robot->tasks.size(), 1u);
}

TEST(AdmissionOverNetwork, AReplayAfterMoreRequestsThanTheManagerRemembersIsStillRefused) {
  Stage stage;
  auto options = stage.options();
  options.admission.actLog = stage.dir / "leonardo.acts";
  options.admission.rate = RateLimit{0, 0};  // no limit: every request reaches the manager
  stage.startRobot(options);
  const SpeechAct command = stage.act(stage.alice, Performative::Command, Task{"bring", {}});
  const auto first = stage.exchange(command, stage.alice);
  ASSERT_TRUE(first);

  // 1,100 other requests (the manager keeps the last 1,024 replies), a hundred at a time.
  constexpr std::size_t kOthers = DialogueManager::kRememberedReplies + 76;
  for (std::size_t sent = 0; sent < kOthers; sent += 100) {
    std::vector<std::uint64_t> ids;
    for (int i = 0; i < 100; ++i) {
      const SpeechAct q = stage.act(stage.alice, Performative::Query, FilterRequest{"cup(c2)"});
      stage.publish(stage.sealed(q, stage.alice));
      ids.push_back(q.id);
    }
    for (auto id : ids) {
      ASSERT_EQ(stage.hear->repliesTo(id).size(), 1u) << "request " << id;
    }
  }
  const auto replies = stage.replay(command, stage.alice);
  ASSERT_GE(replies.size(), 2u);
  EXPECT_EQ(encode(replies.back()), encode(*first));
  EXPECT_EQ(stage.robot->tasks.size(), 1u);
}

TEST(AdmissionOverNetwork, AFloodingPeerIsRefusedPastItsBurstWhileAnotherIsAnswered) {
  Stage stage;
  SimulatedClock robotClock;  // tokens come back only when the test moves it
  auto options = stage.options();
  options.admission.rate = RateLimit{1, 3};
  stage.startRobot(options, &robotClock);
  const auto limitedBefore = stage.robot->agent->rateLimited();

  std::vector<SpeechAct> flood;
  for (int i = 0; i < 10; ++i) {
    flood.push_back(stage.act(stage.mate, Performative::Query, FilterRequest{"cup(c1)"}));
    stage.publish(stage.sealed(flood.back(), stage.mate));
  }
  for (std::size_t i = 0; i < flood.size(); ++i) {
    const auto replies = stage.hear->repliesTo(flood[i].id);
    ASSERT_EQ(replies.size(), 1u) << "request " << i;
    if (i < 3) {
      EXPECT_TRUE(std::holds_alternative<Answer>(replies[0].content)) << "request " << i;
    } else {
      EXPECT_EQ(statusOf(replies[0]).rfind("refused: rate limit: donatello sent more than 1", 0),
                0u)
          << statusOf(replies[0]);
    }
  }
  EXPECT_EQ(stage.robot->agent->rateLimited(), limitedBefore + 7);

  // Alice has a bucket of her own.
  const auto asked = stage.exchange(
      stage.act(stage.alice, Performative::Query, FilterRequest{"cup(c2)"}), stage.alice);
  ASSERT_TRUE(asked);
  EXPECT_TRUE(std::holds_alternative<Answer>(asked->content));
  // A console request over the rate is refused before any console could see it.
  const auto console = stage.exchange(
      stage.act(stage.mate, Performative::Command, ConsoleRequest{ConsoleOp::State, ""}),
      stage.mate);
  ASSERT_TRUE(console && std::holds_alternative<ConsoleReply>(console->content));
  EXPECT_EQ(std::get<ConsoleReply>(console->content).error.rfind("rate limit: ", 0), 0u);
  // A second later donatello has earned one request.
  robotClock.advance(1s);
  const auto earned = stage.exchange(
      stage.act(stage.mate, Performative::Query, FilterRequest{"cup(c1)"}), stage.mate);
  ASSERT_TRUE(earned);
  EXPECT_TRUE(std::holds_alternative<Answer>(earned->content)) << statusOf(*earned);
}

TEST(AdmissionOverNetwork, RequestReliablyReturnsAsSoonAsTheReplyArrives) {
  Stage stage;
  stage.startRobot(stage.options());
  SimulatedClock aliceClock;
  Directory aliceKnows;
  aliceKnows.add(peerOf(stage.robotId, PeerRole::Teammate));
  DialogueAgentOptions aliceOptions;
  aliceOptions.wallClock = [&stage] { return stage.now(); };
  DialogueAgent alice(stage.context, stage.alice, aliceKnows, aliceClock, nullptr, aliceOptions);
  stage.robot->agent->connect(alice.bind("tcp://127.0.0.1:*"));
  alice.connect(stage.robot->outbox);
  alice.start();
  // While the links come up, alice's time flows and she resends every 100 ms.
  aliceClock.runAtFactor(1.0);
  const SpeechAct hello = alice.requestReliably(stage.robotId.id, Performative::Query,
                                                FilterRequest{"cup(c1)"}, kPatience, 100ms);
  ASSERT_TRUE(std::holds_alternative<Answer>(hello.content));
  aliceClock.pause();

  // Now her time stands still: the call can only return because the reply came.
  const TimePoint before = aliceClock.now();
  auto call = std::async(std::launch::async, [&] {
    return alice.requestReliably(stage.robotId.id, Performative::Query, FilterRequest{"cup(c2)"},
                                 2h, 1h);
  });
  const bool returned = call.wait_for(kPatience) == std::future_status::ready;
  if (!returned) {
    aliceClock.advance(3h);  // let it time out, so that the test ends
  }
  ASSERT_TRUE(returned) << "requestReliably waited for its resend interval";
  EXPECT_EQ(aliceClock.now(), before);
  const SpeechAct reply = call.get();
  ASSERT_TRUE(std::holds_alternative<Answer>(reply.content));
  EXPECT_EQ(std::get<Answer>(reply.content).inAll, std::vector<std::string>{"cup(c2)"});
  alice.stop();
}

TEST(AdmissionOverNetwork, ResendReliablyGetsTheOriginalReplyToAKeptActAlsoAfterARestart) {
  Stage stage;
  auto options = stage.options();
  options.admission.actLog = stage.dir / "leonardo.acts";
  stage.startRobot(options);
  Directory aliceKnows;
  aliceKnows.add(peerOf(stage.robotId, PeerRole::Teammate));
  DialogueAgentOptions aliceOptions;
  aliceOptions.wallClock = [&stage] { return stage.now(); };
  // Each incarnation of alice's client links up with the robot of the moment.
  const auto client = [&] {
    auto alice = std::make_unique<DialogueAgent>(stage.context, stage.alice, aliceKnows,
                                                 stage.systemClock, nullptr, aliceOptions);
    stage.robot->agent->connect(alice->bind("tcp://127.0.0.1:*"));
    alice->connect(stage.robot->outbox);
    alice->start();
    return alice;
  };
  auto alice = client();
  const SpeechAct command =
      alice->makeRequest(stage.robotId.id, Performative::Command, Task{"bring", {}});
  EXPECT_EQ(command.sender, stage.alice.id);
  const SpeechAct first = alice->resendReliably(command, kPatience, 20ms);
  EXPECT_EQ(statusOf(first), "accepted: queued as task 1");
  const SpeechAct again = alice->resendReliably(command, kPatience, 20ms);
  EXPECT_EQ(encode(again), encode(first)) << "the same reply act, not a second task";
  EXPECT_EQ(stage.robot->tasks.size(), 1u);

  alice.reset();
  stage.stopRobot();
  stage.startRobot(options);
  alice = client();
  const SpeechAct afterRestart = alice->resendReliably(command, kPatience, 20ms);
  EXPECT_EQ(encode(afterRestart), encode(first));
  EXPECT_EQ(stage.robot->tasks.size(), 0u) << "carried out again after the restart";
}

TEST(AdmissionOverNetwork, ResendReliablyRefusesAnActThatIsNoRequestOfItsOwn) {
  Stage stage;
  Directory aliceKnows;
  aliceKnows.add(peerOf(stage.robotId, PeerRole::Teammate));
  DialogueAgent alice(stage.context, stage.alice, aliceKnows, stage.systemClock);
  SpeechAct foreign =
      alice.makeRequest(stage.robotId.id, Performative::Query, FilterRequest{"cup(c1)"});
  foreign.sender = stage.mate.id;
  EXPECT_THROW(alice.resendReliably(foreign, 1s, 100ms), InputError);
  SpeechAct reply = alice.makeRequest(stage.robotId.id, Performative::Inform, Status{true, "ok"});
  reply.answers = 42;
  EXPECT_THROW(alice.resendReliably(reply, 1s, 100ms), InputError);
  EXPECT_THROW(alice.makeRequest(stage.robotId.id, Performative::Query, Task{"bring", {}}),
               InputError);
}
