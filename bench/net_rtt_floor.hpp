#pragma once

// The floor peers of bench/net_rtt: what this machine allows any two-process round trip at the
// least, measured in the same run as the middleware.
//   pipe        two pipes (FIFOs), one each way: the payload written and read back (two wake-ups)
//   tcp-socket  a blocking TCP socket pair on 127.0.0.1 with TCP_NODELAY, length-prefixed
//               payload, the echo copying it into its reply: what any middleware over TCP pays
#include <string>

namespace knowteam::bench::rtt {

// transport: pipe or tcp. argv[1..] are the ping options.
int runFloor(const std::string& role, const std::string& transport, int argc, char** argv);

}  // namespace knowteam::bench::rtt
