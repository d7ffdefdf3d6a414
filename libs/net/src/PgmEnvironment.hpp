#pragma once

namespace knowteam::net::detail {

// OpenPGM, which ZeroMQ's epgm:// and pgm:// transports run on, started once per process.
//
// zmq_ctx_new() calls pgm_init() and the context's termination pgm_shutdown(). OpenPGM counts
// those calls and returns at once from every pgm_init() but the first, even while the first is
// still filling in its function tables (its clock among them): contexts created at the same moment
// in several threads let a PGM socket call a null clock inside pgm_bind3(). So every Context calls
// startPgmOnce() before it creates its ZeroMQ context: the first call initialises OpenPGM
// completely under std::call_once, and the reference it keeps is never given back, so OpenPGM is
// never torn down and started again under a running context.
void startPgmOnce() noexcept;

// Throws SystemError when OpenPGM could not start (a multicast endpoint cannot work then).
void requirePgm();

}  // namespace knowteam::net::detail
