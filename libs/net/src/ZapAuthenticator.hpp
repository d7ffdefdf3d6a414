#pragma once

#include <zmq.hpp>

#include <array>
#include <atomic>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "knowteam/core/Logger.hpp"

namespace knowteam::net {

// ZeroMQ's authentication protocol (ZAP, RFC 27) for CURVE: a thread answering the context's
// requests on inproc://zeromq.zap.01. Without it libzmq lets every client key in; with it only
// the keys allowed for a server's ZAP domain get through. Stops when the context shuts down.
class ZapAuthenticator {
 public:
  ZapAuthenticator(zmq::context_t& context, Logger logger);
  ~ZapAuthenticator();
  ZapAuthenticator(const ZapAuthenticator&) = delete;
  ZapAuthenticator& operator=(const ZapAuthenticator&) = delete;

  void allow(const std::string& domain, const std::array<std::uint8_t, 32>& publicKey);
  std::uint64_t accepted() const { return accepted_.load(); }
  std::uint64_t refused() const { return refused_.load(); }

 private:
  void run();
  bool isAllowed(const std::string& domain, const std::string& key) const;

  Logger logger_;
  zmq::socket_t socket_;
  mutable std::mutex mutex_;
  std::map<std::string, std::set<std::string>> allowed_;  // domain -> 32-byte binary keys
  std::atomic<std::uint64_t> accepted_{0};
  std::atomic<std::uint64_t> refused_{0};
  std::thread thread_;
};

}  // namespace knowteam::net
