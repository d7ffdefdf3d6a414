#include "knowteam/net/Context.hpp"

#include <array>

#include "PgmEnvironment.hpp"
#include "ZapAuthenticator.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/net/CurveKeyPair.hpp"

namespace knowteam::net {
namespace {

// OpenPGM must be running before zmq_ctx_new() touches it (PgmEnvironment.hpp).
int withPgmStarted(int ioThreads) {
  detail::startPgmOnce();
  return ioThreads;
}

}  // namespace

Context::Context(Logger logger, int ioThreads)
    : logger_(std::move(logger)), context_(withPgmStarted(ioThreads)) {}

Context::~Context() {
  // Ends the authenticator's blocking recv(); sockets still open elsewhere would make close()
  // wait, which is why Publishers and Subscribers must be gone first.
  context_.shutdown();
  authenticator_.reset();
  context_.close();
}

void Context::allowCurveClient(const std::string& domain, const std::string& clientPublicKey) {
  checkZ85Key(clientPublicKey, "the CURVE client key");
  std::array<std::uint8_t, 32> binary{};
  if (zmq_z85_decode(binary.data(), clientPublicKey.c_str()) == nullptr) {
    throw InputError("the CURVE client key is not valid Z85");
  }
  std::lock_guard lock(mutex_);
  if (!authenticator_) {
    authenticator_ = std::make_unique<ZapAuthenticator>(context_, logger_.child("zap"));
  }
  authenticator_->allow(domain, binary);
}

std::uint64_t Context::curveAccepted() const {
  std::lock_guard lock(mutex_);
  return authenticator_ ? authenticator_->accepted() : 0;
}

std::uint64_t Context::curveRefused() const {
  std::lock_guard lock(mutex_);
  return authenticator_ ? authenticator_->refused() : 0;
}

}  // namespace knowteam::net
