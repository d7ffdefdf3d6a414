#include "ZapAuthenticator.hpp"

#include <vector>

namespace knowteam::net {

ZapAuthenticator::ZapAuthenticator(zmq::context_t& context, Logger logger)
    : logger_(std::move(logger)), socket_(context, zmq::socket_type::rep) {
  socket_.set(zmq::sockopt::linger, 0);
  // Bound here, before any CURVE server exists, so that no handshake finds nobody to ask.
  socket_.bind("inproc://zeromq.zap.01");
  thread_ = std::thread([this] { run(); });
}

ZapAuthenticator::~ZapAuthenticator() {
  // The owning Context shuts its zmq context down first; recv() then fails with ETERM.
  if (thread_.joinable()) {
    thread_.join();
  }
}

void ZapAuthenticator::allow(const std::string& domain,
                             const std::array<std::uint8_t, 32>& publicKey) {
  std::lock_guard lock(mutex_);
  allowed_[domain].insert(std::string(publicKey.begin(), publicKey.end()));
}

bool ZapAuthenticator::isAllowed(const std::string& domain, const std::string& key) const {
  std::lock_guard lock(mutex_);
  const auto it = allowed_.find(domain);
  return it != allowed_.end() && it->second.count(key) > 0;
}

void ZapAuthenticator::run() {
  try {
    while (true) {
      // version, request id, domain, address, routing id, mechanism, credentials...
      std::vector<zmq::message_t> request;
      do {
        zmq::message_t part;
        if (!socket_.recv(part)) {
          return;
        }
        request.push_back(std::move(part));
      } while (request.back().more());

      std::string status = "400";
      std::string text = "refused";
      if (request.size() >= 7 && request[0].to_string() == "1.0" &&
          request[5].to_string() == "CURVE" && request[6].size() == 32 &&
          isAllowed(request[2].to_string(), request[6].to_string())) {
        status = "200";
        text = "OK";
        ++accepted_;
      } else {
        ++refused_;
        logger_.debug("CURVE client from {} refused for domain '{}'",
                      request.size() > 3 ? request[3].to_string() : "?",
                      request.size() > 2 ? request[2].to_string() : "?");
      }
      const std::string requestId = request.size() > 1 ? request[1].to_string() : "";
      socket_.send(zmq::buffer(std::string_view("1.0")), zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(requestId), zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(status), zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(text), zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(std::string_view("")), zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(std::string_view("")), zmq::send_flags::none);
    }
  } catch (const zmq::error_t& e) {
    if (e.num() != ETERM) {
      logger_.error("CURVE authenticator stopped: {}", e.what());
    }
  }
  socket_.close();
}

}  // namespace knowteam::net
