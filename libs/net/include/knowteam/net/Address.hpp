#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace knowteam::net {

enum class Transport { Ipc, Tcp, Epgm, Pgm, Norm, Inproc };

std::string_view toString(Transport transport);

// A ZeroMQ endpoint that KnowTeam has checked before handing it to ZeroMQ, so that a typo is
// reported as "what is wrong with which address" instead of a bare EINVAL. Forms:
//   ipc://<path>                  (a path, or @name for Linux's abstract namespace)
//   tcp://<host>:<port>           (host may be * when binding; port may be * for an ephemeral one)
//   epgm://<interface>;<group>:<port>, pgm://... (group: an IPv4 multicast address)
//   norm://[<node id>,][<interface>;]<group>:<port>
//   inproc://<name>               (within one process, for tests and in-process teams)
class Address {
 public:
  // Throws InputError naming the address and what is wrong with it.
  static Address parse(std::string_view text);

  Transport transport() const { return transport_; }
  const std::string& text() const { return text_; }
  // Multicast transports deliver to every subscriber of the group; CURVE cannot run on them.
  bool isMulticast() const {
    return transport_ == Transport::Epgm || transport_ == Transport::Pgm ||
           transport_ == Transport::Norm;
  }

 private:
  Address(Transport transport, std::string text) : transport_(transport), text_(std::move(text)) {}

  Transport transport_;
  std::string text_;
};

}  // namespace knowteam::net
