#include "knowteam/net/Address.hpp"

#include <arpa/inet.h>
#include <charconv>
#include <sys/un.h>

#include "knowteam/core/Error.hpp"

namespace knowteam::net {
namespace {

[[noreturn]] void fail(std::string_view address, const std::string& why) {
  throw InputError("bad address: " + why, Location::ofElement(std::string(address)));
}

void checkPort(std::string_view address, std::string_view port, bool allowAny) {
  if (allowAny && port == "*") {
    return;
  }
  unsigned value = 0;
  const auto* end = port.data() + port.size();
  const auto [ptr, ec] = std::from_chars(port.data(), end, value);
  if (port.empty() || ec != std::errc{} || ptr != end || value == 0 || value > 65535) {
    fail(address, "port '" + std::string(port) + "' is not a number from 1 to 65535" +
                      (allowAny ? " or *" : ""));
  }
}

// Splits "<host>:<port>" at the last colon (so IPv6 "[::1]:5555" works).
std::pair<std::string_view, std::string_view> splitHostPort(std::string_view address,
                                                            std::string_view rest) {
  const auto colon = rest.rfind(':');
  if (colon == std::string_view::npos) {
    fail(address, "expected <host>:<port> after the scheme, got '" + std::string(rest) + "'");
  }
  return {rest.substr(0, colon), rest.substr(colon + 1)};
}

void checkMulticastGroup(std::string_view address, std::string_view group) {
  in_addr parsed{};
  const std::string g(group);
  if (inet_pton(AF_INET, g.c_str(), &parsed) != 1) {
    fail(address, "multicast group '" + g + "' is not an IPv4 address");
  }
  const auto first = static_cast<unsigned>(ntohl(parsed.s_addr) >> 24);
  if (first < 224 || first > 239) {
    fail(address, "'" + g + "' is not a multicast group (224.0.0.0 to 239.255.255.255)");
  }
}

Transport parseScheme(std::string_view address, std::string_view scheme) {
  if (scheme == "ipc")
    return Transport::Ipc;
  if (scheme == "tcp")
    return Transport::Tcp;
  if (scheme == "epgm")
    return Transport::Epgm;
  if (scheme == "pgm")
    return Transport::Pgm;
  if (scheme == "norm")
    return Transport::Norm;
  if (scheme == "inproc")
    return Transport::Inproc;
  fail(address, "unknown transport '" + std::string(scheme) +
                    "' (use ipc://, tcp://, epgm://, pgm://, norm:// or inproc://)");
}

}  // namespace

std::string_view toString(Transport transport) {
  switch (transport) {
    case Transport::Ipc:
      return "ipc";
    case Transport::Tcp:
      return "tcp";
    case Transport::Epgm:
      return "epgm";
    case Transport::Pgm:
      return "pgm";
    case Transport::Norm:
      return "norm";
    case Transport::Inproc:
      return "inproc";
  }
  return "?";
}

Address Address::parse(std::string_view text) {
  const auto sep = text.find("://");
  if (sep == std::string_view::npos || sep == 0) {
    fail(text, "expected <transport>://<endpoint>, e.g. tcp://127.0.0.1:5555");
  }
  const Transport transport = parseScheme(text, text.substr(0, sep));
  const std::string_view rest = text.substr(sep + 3);
  if (rest.empty()) {
    fail(text, "nothing after '" + std::string(text.substr(0, sep + 3)) + "'");
  }
  switch (transport) {
    case Transport::Ipc: {
      // sun_path holds the path and its terminating NUL.
      if (rest.size() >= sizeof(sockaddr_un::sun_path)) {
        fail(text, "ipc path is " + std::to_string(rest.size()) + " bytes; at most " +
                       std::to_string(sizeof(sockaddr_un::sun_path) - 1) + " fit");
      }
      break;
    }
    case Transport::Tcp: {
      const auto [host, port] = splitHostPort(text, rest);
      if (host.empty()) {
        fail(text, "no host before the port (use * to bind to every interface)");
      }
      checkPort(text, port, true);
      break;
    }
    case Transport::Epgm:
    case Transport::Pgm: {
      const auto semi = rest.find(';');
      if (semi == std::string_view::npos || semi == 0) {
        fail(text,
             "expected <interface>;<multicast group>:<port>, e.g. epgm://eth0;239.192.1.1:5555");
      }
      const auto [group, port] = splitHostPort(text, rest.substr(semi + 1));
      checkMulticastGroup(text, group);
      checkPort(text, port, false);
      break;
    }
    case Transport::Norm: {
      std::string_view endpoint = rest;
      if (const auto comma = endpoint.find(','); comma != std::string_view::npos) {
        endpoint = endpoint.substr(comma + 1);
      }
      if (const auto semi = endpoint.find(';'); semi != std::string_view::npos) {
        endpoint = endpoint.substr(semi + 1);
      }
      const auto [group, port] = splitHostPort(text, endpoint);
      checkMulticastGroup(text, group);
      checkPort(text, port, false);
      break;
    }
    case Transport::Inproc:
      break;
  }
  return Address(transport, std::string(text));
}

}  // namespace knowteam::net
