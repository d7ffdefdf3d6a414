#include "Sockets.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include "PgmEnvironment.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::net::detail {
namespace {

// OpenPGM names an interface by name or by one of its IPv4 addresses. Checked here because
// libzmq reports a missing one only as EINVAL (and leaks the parsed address doing so).
bool interfaceExists(const std::string& name) {
  ifaddrs* list = nullptr;
  if (::getifaddrs(&list) != 0) {
    return true;  // cannot tell; let ZeroMQ decide
  }
  bool found = false;
  for (const ifaddrs* i = list; i != nullptr && !found; i = i->ifa_next) {
    if (i->ifa_name != nullptr && name == i->ifa_name) {
      found = true;
    } else if (i->ifa_addr != nullptr && i->ifa_addr->sa_family == AF_INET) {
      char text[INET_ADDRSTRLEN] = {};
      const auto* in = reinterpret_cast<const sockaddr_in*>(i->ifa_addr);
      found = ::inet_ntop(AF_INET, &in->sin_addr, text, sizeof text) != nullptr && name == text;
    }
  }
  ::freeifaddrs(list);
  return found;
}

Address checked(std::string_view address, bool curve) {
  Address parsed = Address::parse(address);
  if (parsed.transport() == Transport::Epgm || parsed.transport() == Transport::Pgm) {
    const std::string& text = parsed.text();
    const auto start = text.find("://") + 3;
    const std::string interface = text.substr(start, text.find(';') - start);
    if (!interfaceExists(interface)) {
      throw SystemError("no network interface '" + interface +
                            "' here (give its name or IPv4 address; 'ip -br addr' lists them)",
                        Location::ofElement(text));
    }
    requirePgm();
  }
  if (curve && parsed.isMulticast()) {
    throw StateError(
        "CURVE encryption needs a connection (tcp:// or ipc://); multicast cannot carry it",
        Location::ofElement(std::string(address)));
  }
  return parsed;
}

[[noreturn]] void refused(const char* what, const Address& address, const zmq::error_t& e) {
  std::string hint;
  if (e.num() == EADDRINUSE) {
    hint = " (another socket is bound there)";
  } else if (e.num() == ENODEV) {
    hint = " (no such network interface)";
  } else if (e.num() == EPROTONOSUPPORT) {
    hint = " (this ZeroMQ build lacks the transport)";
  }
  throw SystemError(std::string("cannot ") + what + ": " + e.what() + hint,
                    Location::ofElement(address.text()));
}

}  // namespace

std::string curveDomain(const CurveKeyPair& team) {
  return "knowteam/" + team.publicKey;
}

void makeCurveServer(Context& context, zmq::socket_t& socket, const CurveKeyPair& team) {
  checkZ85Key(team.secretKey, "the team's secret key");
  context.allowCurveClient(curveDomain(team), team.publicKey);
  socket.set(zmq::sockopt::curve_server, true);
  socket.set(zmq::sockopt::curve_secretkey, team.secretKey);
  socket.set(zmq::sockopt::zap_domain, curveDomain(team));
}

void makeCurveClient(zmq::socket_t& socket, const CurveKeyPair& team) {
  checkZ85Key(team.publicKey, "the team's public key");
  checkZ85Key(team.secretKey, "the team's secret key");
  socket.set(zmq::sockopt::curve_serverkey, team.publicKey);
  socket.set(zmq::sockopt::curve_publickey, team.publicKey);
  socket.set(zmq::sockopt::curve_secretkey, team.secretKey);
}

std::string bindChecked(zmq::socket_t& socket, std::string_view address, bool curve) {
  const Address parsed = checked(address, curve);
  try {
    socket.bind(parsed.text());
    return socket.get(zmq::sockopt::last_endpoint);
  } catch (const zmq::error_t& e) {
    refused("bind", parsed, e);
  }
}

void connectChecked(zmq::socket_t& socket, std::string_view address, bool curve) {
  const Address parsed = checked(address, curve);
  try {
    socket.connect(parsed.text());
  } catch (const zmq::error_t& e) {
    refused("connect", parsed, e);
  }
}

}  // namespace knowteam::net::detail
