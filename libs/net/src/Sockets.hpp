#pragma once

#include <zmq.hpp>

#include <optional>
#include <string>
#include <string_view>

#include "knowteam/net/Address.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/net/CurveKeyPair.hpp"

// Socket set-up shared by Publisher and Subscriber.
namespace knowteam::net::detail {

// The ZAP domain of a team's CURVE servers: one per team key.
std::string curveDomain(const CurveKeyPair& team);

void makeCurveServer(Context& context, zmq::socket_t& socket, const CurveKeyPair& team);
void makeCurveClient(zmq::socket_t& socket, const CurveKeyPair& team);

// Checks the address against the socket's options, then binds or connects. Throws InputError
// for a bad address, StateError for CURVE on multicast, SystemError when ZeroMQ refuses.
// bind returns the endpoint ZeroMQ resolved (tcp://127.0.0.1:* becomes the real port).
std::string bindChecked(zmq::socket_t& socket, std::string_view address, bool curve);
void connectChecked(zmq::socket_t& socket, std::string_view address, bool curve);

}  // namespace knowteam::net::detail
