#pragma once

#include <zmq.hpp>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "knowteam/core/Logger.hpp"

namespace knowteam::net {

class ZapAuthenticator;

// One ZeroMQ context and the CURVE authenticator that serves it. Every Publisher and Subscriber
// is made on a Context; the Context must outlive them. There is no process-wide instance: two
// agents in one process each make their own.
class Context {
 public:
  explicit Context(Logger logger = {}, int ioThreads = 1);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  zmq::context_t& zmq() { return context_; }
  const Logger& logger() const { return logger_; }

  // Lets CURVE clients whose public key is `clientPublicKey` (Z85) into servers of `domain`.
  // Starts the authenticator on first use.
  void allowCurveClient(const std::string& domain, const std::string& clientPublicKey);

  // Handshakes the authenticator accepted and refused so far.
  std::uint64_t curveAccepted() const;
  std::uint64_t curveRefused() const;

 private:
  Logger logger_;
  zmq::context_t context_;
  mutable std::mutex mutex_;  // guards authenticator_ creation
  std::unique_ptr<ZapAuthenticator> authenticator_;
};

}  // namespace knowteam::net
