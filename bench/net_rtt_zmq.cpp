#include "net_rtt_zmq.hpp"

#include <capnp/message.h>
#include <zmq.hpp>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <unistd.h>

#include "knowteam/net/MessagePool.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"
#include "net_rtt.capnp.h"
#include "net_rtt_common.hpp"

namespace knowteam::bench::rtt {

namespace {

constexpr int kQueue = 100000;
constexpr int kRateKbps = 10000000;  // epgm: 10 Gbit/s, i.e. no rate limit on loopback

template <typename Socket>
void attach(Socket& socket, const std::string& address, bool bind, bool multicast) {
  if (bind && !multicast) {
    socket.bind(address);
  } else {
    socket.connect(address);
  }
}

}  // namespace

Endpoints endpointsFor(const std::string& transport) {
  const std::string tag = std::to_string(::getppid());
  if (transport == "ipc") {
    return {"ipc:///tmp/knowteam-rtt-" + tag + "-ping", "ipc:///tmp/knowteam-rtt-" + tag + "-echo"};
  }
  if (transport == "tcp") {
    return {"tcp://127.0.0.1:47101", "tcp://127.0.0.1:47102"};
  }
  return {"epgm://127.0.0.1;239.192.20.1:47111", "epgm://127.0.0.1;239.192.20.2:47112", true};
}

int runKnowTeam(const std::string& role, const std::string& transport, int argc, char** argv) {
  const Endpoints e = endpointsFor(transport);
  const bool ping = role == "ping";
  net::Context context;
  net::PublisherOptions po;
  po.sendQueueLimit = kQueue;
  po.multicastRateKbps = kRateKbps;
  po.maxMessageBytes = 64u << 20;
  // For measuring where one frame per segment starts to pay (docs/BENCHMARKS.md "net").
  if (const char* minBytes = std::getenv("NET_RTT_ZERO_COPY_MIN"))
    po.zeroCopyMinBytes = std::strtoull(minBytes, nullptr, 10);
  net::Publisher pub(context, po);
  net::SubscriberOptions so;
  so.receiveQueueLimit = kQueue;
  so.multicastRateKbps = kRateKbps;
  net::Subscriber sub(context, so);
  if (e.multicast) {
    pub.connect(ping ? e.pingPublishes : e.echoPublishes);
  } else {
    pub.bind(ping ? e.pingPublishes : e.echoPublishes);
  }
  sub.connect(ping ? e.echoPublishes : e.pingPublishes);
  sub.subscribe(ping ? "pong" : "ping");

  // Each message is built in a builder of its own from a pool that reuses their memory, and moved
  // into publish(): the publisher sends large ones straight from the builder's segments (no
  // copy) and the builder goes back to the pool when ZeroMQ is done with it; small ones are
  // copied into one frame. What an application sending large messages does (docs/USER_GUIDE.md).
  net::MessagePool pool;
  if (!ping) {
    sub.on<Ping>([&](const net::MessageInfo&, Ping::Reader in) {
      auto reply = pool.make();
      reply->setRoot(in);  // a real echo reads the message and builds its answer
      pub.publish<Ping>("pong", std::move(reply));
    });
    while (true) {
      sub.poll(std::chrono::milliseconds(1000));
    }
  }
  std::uint32_t last = ~0u;
  sub.on<Ping>([&](const net::MessageInfo&, Ping::Reader in) { last = in.getId(); });
  const PingOptions options = parsePingOptions(argc, argv, 1);
  return runPing(
      options,
      [&](std::uint32_t id, std::size_t ints) {
        auto message = pool.make();
        auto p = message->initRoot<Ping>();
        p.setId(id);
        auto payload = p.initPayload(static_cast<unsigned>(ints));
        for (unsigned i = 0; i < ints; ++i)
          payload.set(i, static_cast<std::int32_t>(i));
        pub.publish<Ping>("ping", std::move(message));
      },
      [&](std::uint32_t id, std::chrono::milliseconds timeout) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (last != id) {
          const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
              deadline - std::chrono::steady_clock::now());
          if (left.count() < 0)
            return false;
          sub.poll(left + std::chrono::milliseconds(1), 1);
        }
        return true;
      });
}

int runRawZmq(const std::string& role, const std::string& transport, int argc, char** argv) {
  const Endpoints e = endpointsFor(transport);
  const bool ping = role == "ping";
  zmq::context_t context(1);
  zmq::socket_t pub(context, zmq::socket_type::pub);
  zmq::socket_t sub(context, zmq::socket_type::sub);
  for (auto* s : {&pub, &sub}) {
    s->set(zmq::sockopt::sndhwm, kQueue);
    s->set(zmq::sockopt::rcvhwm, kQueue);
    s->set(zmq::sockopt::rate, kRateKbps);
    s->set(zmq::sockopt::linger, 0);
  }
  attach(pub, ping ? e.pingPublishes : e.echoPublishes, true, e.multicast);
  sub.connect(ping ? e.echoPublishes : e.pingPublishes);
  sub.set(zmq::sockopt::subscribe, "");
  if (!ping) {
    while (true) {
      zmq::message_t message;
      if (sub.recv(message)) {
        // Like the KnowTeam echo, it builds its answer from what it read instead of bouncing
        // ZeroMQ's buffer back untouched.
        zmq::message_t reply(message.data(), message.size());
        pub.send(reply, zmq::send_flags::none);
      }
    }
  }
  const PingOptions options = parsePingOptions(argc, argv, 1);
  return runPing(
      options,
      [&](std::uint32_t id, std::size_t ints) {
        zmq::message_t message(4 + 4 * ints);
        auto* bytes = static_cast<char*>(message.data());
        std::memcpy(bytes, &id, 4);
        for (std::size_t i = 0; i < ints; ++i) {
          const auto v = static_cast<std::int32_t>(i);
          std::memcpy(bytes + 4 + 4 * i, &v, 4);
        }
        pub.send(message, zmq::send_flags::none);
      },
      [&](std::uint32_t id, std::chrono::milliseconds timeout) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (true) {
          const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
              deadline - std::chrono::steady_clock::now());
          if (left.count() < 0)
            return false;
          zmq::pollitem_t items[] = {{sub.handle(), 0, ZMQ_POLLIN, 0}};
          zmq::poll(items, 1, left + std::chrono::milliseconds(1));
          zmq::message_t message;
          while (sub.recv(message, zmq::recv_flags::dontwait)) {
            std::uint32_t got = 0;
            if (message.size() >= 4)
              std::memcpy(&got, message.data(), 4);
            if (got == id)
              return true;
          }
        }
      });
}

}  // namespace knowteam::bench::rtt
