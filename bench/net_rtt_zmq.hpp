#pragma once

// The KnowTeam and raw-ZeroMQ peers of bench/net_rtt: the same PUB/SUB sockets and options,
// once through libs/net (Cap'n Proto, envelope, typed dispatch) and once with raw bytes.
#include <string>

namespace knowteam::bench::rtt {

struct Endpoints {
  std::string pingPublishes;  // the ping side binds (or joins) here; the echo side listens
  std::string echoPublishes;
  bool multicast = false;
};

// transport: ipc, tcp or epgm.
Endpoints endpointsFor(const std::string& transport);

int runKnowTeam(const std::string& role, const std::string& transport, int argc, char** argv);
int runRawZmq(const std::string& role, const std::string& transport, int argc, char** argv);

}  // namespace knowteam::bench::rtt
