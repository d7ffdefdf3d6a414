#include <capnp/message.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include "NetTestSupport.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"
#include "knowteam/net/test/TestMessages.capnp.h"

namespace knowteam::net {
namespace {

using namespace std::chrono_literals;

void send(Publisher& pub, std::uint32_t count) {
  capnp::MallocMessageBuilder message;
  message.initRoot<net::test::Greeting>().setCount(count);
  pub.publish<net::test::Greeting>("team", message);
}

struct Counting {
  test::Inbox<std::uint32_t> inbox;
  void attach(Subscriber& sub) {
    sub.on<net::test::Greeting>(
        [this](const MessageInfo&, net::test::Greeting::Reader g) { inbox.push(g.getCount()); });
    sub.subscribe("team");
    sub.start();
  }
};

TEST(Curve, OnlyHoldersOfTheTeamKeyReceive) {
  const CurveKeyPair team = CurveKeyPair::generate();
  const CurveKeyPair otherTeam = CurveKeyPair::generate();
  // Handlers' state outlives the subscribers whose receive threads call them.
  Counting memberInbox, ipcInbox, wrongInbox, plainInbox;
  Context context;
  Publisher pub(context, [&] {
    PublisherOptions o;
    o.curveTeamKey = team;
    return o;
  }());
  const std::string tcp = pub.bind("tcp://127.0.0.1:*");
  const std::string ipc = "ipc:///tmp/knowteam-curve-" + std::to_string(::getpid());
  pub.bind(ipc);

  Subscriber member(context, [&] {
    SubscriberOptions o;
    o.curveTeamKey = team;
    return o;
  }());
  member.connect(tcp);
  memberInbox.attach(member);

  Subscriber overIpc(context, [&] {
    SubscriberOptions o;
    o.curveTeamKey = team;
    return o;
  }());
  overIpc.connect(ipc);
  ipcInbox.attach(overIpc);

  Subscriber wrongTeam(context, [&] {
    SubscriberOptions o;
    o.curveTeamKey = otherTeam;
    return o;
  }());
  wrongTeam.connect(tcp);
  wrongInbox.attach(wrongTeam);

  Subscriber plain(context);
  plain.connect(tcp);
  plainInbox.attach(plain);

  // An outsider who knows the team's public key (it is public) but not its secret: the
  // handshake gets as far as authentication, where the authenticator refuses it.
  zmq::socket_t outsider(context.zmq(), zmq::socket_type::sub);
  const CurveKeyPair own = CurveKeyPair::generate();
  outsider.set(zmq::sockopt::curve_serverkey, team.publicKey);
  outsider.set(zmq::sockopt::curve_publickey, own.publicKey);
  outsider.set(zmq::sockopt::curve_secretkey, own.secretKey);
  outsider.set(zmq::sockopt::subscribe, "");
  outsider.set(zmq::sockopt::linger, 0);
  outsider.connect(tcp);

  std::uint32_t n = 0;
  ASSERT_TRUE(test::primeUntil([&] { send(pub, n++); },
                               [&](std::chrono::milliseconds t) {
                                 return memberInbox.inbox.waitFor(1, t) &&
                                        ipcInbox.inbox.waitFor(1, t) && context.curveRefused() >= 1;
                               }));
  EXPECT_GE(context.curveAccepted(), 2u);
  const std::uint32_t last = n + 50;
  while (n <= last) {
    send(pub, n++);
  }
  // One connection delivers in order, so the last number arriving means all before it did (the
  // inboxes may also hold probes from the priming, however many that took).
  const auto gotLast = [last](const std::vector<std::uint32_t>& items) {
    return !items.empty() && items.back() == last;
  };
  ASSERT_TRUE(memberInbox.inbox.waitUntil(gotLast));
  ASSERT_TRUE(ipcInbox.inbox.waitUntil(gotLast));
  // The members have everything up to the last message; the others have nothing at all.
  member.stop();
  wrongTeam.stop();
  plain.stop();
  EXPECT_EQ(wrongInbox.inbox.size(), 0u);
  EXPECT_EQ(plainInbox.inbox.size(), 0u);
  EXPECT_EQ(wrongTeam.counters().bytes, 0u);
  EXPECT_EQ(plain.counters().bytes, 0u);
  zmq::message_t stolen;
  EXPECT_FALSE(outsider.recv(stolen, zmq::recv_flags::dontwait));
  outsider.close();
  ::unlink(ipc.substr(6).c_str());
}

TEST(Curve, MulticastCannotCarryCurve) {
  const CurveKeyPair team = CurveKeyPair::generate();
  Context context;
  Publisher pub(context, [&] {
    PublisherOptions o;
    o.curveTeamKey = team;
    return o;
  }());
  try {
    pub.connect("epgm://lo;239.192.1.1:5555");
    FAIL();
  } catch (const StateError& e) {
    EXPECT_NE(std::string(e.what()).find("CURVE encryption needs a connection"), std::string::npos);
  }
  Subscriber sub(context, [&] {
    SubscriberOptions o;
    o.curveTeamKey = team;
    return o;
  }());
  EXPECT_THROW(sub.connect("norm://lo;239.192.1.1:5555"), StateError);
  EXPECT_THROW(Publisher(context,
                         [&] {
                           PublisherOptions o;
                           o.curveTeamKey = CurveKeyPair{"x", "y"};
                           return o;
                         }()),
               InputError);
}

}  // namespace
}  // namespace knowteam::net
