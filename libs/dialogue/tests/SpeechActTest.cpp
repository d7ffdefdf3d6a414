#include <capnp/message.h>
#include <gtest/gtest.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/dialogue/Sealer.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"

using namespace knowteam;
using namespace knowteam::dialogue;

namespace {
SpeechAct sample() {
  SpeechAct act;
  act.id = 42;
  act.answers = 7;
  act.sender = AgentId(11);
  act.receivers = {AgentId(12), AgentId(13)};
  act.performative = Performative::Command;
  act.timeNs = 1234567890123;
  act.content = Task{"bring", {{"colour", "red"}, {"to", "office"}}};
  return act;
}
}  // namespace

TEST(SpeechAct, RoundTripsThroughCapnProto) {
  const SpeechAct act = sample();
  const SpeechAct back = decode(encode(act));
  EXPECT_EQ(back.id, 42u);
  EXPECT_EQ(back.answers, 7u);
  EXPECT_EQ(back.sender, AgentId(11));
  EXPECT_EQ(back.receivers, act.receivers);
  EXPECT_EQ(back.performative, Performative::Command);
  EXPECT_EQ(back.timeNs, act.timeNs);
  const auto& task = std::get<Task>(back.content);
  EXPECT_EQ(task.name, "bring");
  EXPECT_EQ(task.parameters, std::get<Task>(act.content).parameters);

  SpeechAct answer;
  answer.performative = Performative::Inform;
  answer.content = Answer{{"a(1)"}, {"a(1)", "b"}, 2};
  const Answer a = std::get<Answer>(decode(encode(answer)).content);
  EXPECT_EQ(a.inSome, (std::vector<std::string>{"a(1)", "b"}));
  EXPECT_EQ(a.models, 2u);
}

TEST(SpeechAct, ConsoleRequestsAndRepliesRoundTrip) {
  SpeechAct request = sample();
  request.content = ConsoleRequest{ConsoleOp::Undo, "add base <<END\np.\nEND"};
  const auto r = std::get<ConsoleRequest>(decode(encode(request)).content);
  EXPECT_EQ(r.op, ConsoleOp::Undo);
  EXPECT_EQ(r.command, "add base <<END\np.\nEND");

  SpeechAct reply = sample();
  reply.performative = Performative::Inform;
  reply.content =
      ConsoleReply{true, "out", "", {"solve", "ground base"}, "atoms 3", "p q", {"1: x"}};
  const auto back = std::get<ConsoleReply>(decode(encode(reply)).content);
  EXPECT_TRUE(back.ok);
  EXPECT_EQ(back.output, "out");
  EXPECT_EQ(back.history, (std::vector<std::string>{"solve", "ground base"}));
  EXPECT_EQ(back.statistics, "atoms 3");
  EXPECT_EQ(back.models, "p q");
  EXPECT_EQ(back.queries, (std::vector<std::string>{"1: x"}));

  request.performative = Performative::Query;  // a console request is a Command
  EXPECT_THROW(encode(request), InputError);
}

TEST(SpeechAct, PerformativeAndContentMustFit) {
  SpeechAct act = sample();
  act.performative = Performative::Query;  // a Query cannot carry a task
  EXPECT_THROW(encode(act), InputError);
}

TEST(SpeechAct, GarbageIsAnInputErrorNotACrash) {
  std::vector<std::byte> junk(64, std::byte{0xff});
  EXPECT_THROW(decode(junk), InputError);
  EXPECT_THROW(decode(std::vector<std::byte>(3)), InputError);
  auto bytes = encode(sample());
  bytes.resize(bytes.size() / 2 / 8 * 8);
  EXPECT_THROW(decode(bytes), InputError);
}

TEST(Sealer, OnlyTheReceiverOpensAndLearnsTheSender) {
  const Identity alice = Identity::generate("alice");
  const Identity bob = Identity::generate("bob");
  const Identity eve = Identity::generate("eve");
  capnp::MallocMessageBuilder message;
  seal(sample(), alice, bob.keys.publicKey, message);
  auto sealed = message.getRoot<schema::SealedAct>().asReader();
  const Opened opened = open(sealed, bob);
  EXPECT_EQ(opened.senderKey, alice.keys.publicKey);
  EXPECT_EQ(opened.act.id, 42u);
  EXPECT_THROW(open(sealed, eve), InputError);

  // One flipped byte of the box: refused.
  auto box = message.getRoot<schema::SealedAct>().getBox();
  box[box.size() / 2] ^= 0x01;
  EXPECT_THROW(open(message.getRoot<schema::SealedAct>().asReader(), bob), InputError);
}
