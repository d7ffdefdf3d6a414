#include "knowteam/net/CurveKeyPair.hpp"

#include <zmq.h>

#include <array>
#include <cstring>

#include "knowteam/core/Error.hpp"

namespace knowteam::net {

void checkZ85Key(std::string_view key, std::string_view what) {
  static constexpr std::string_view kAlphabet =
      "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ.-:+=^!/*?&<>()[]{}@%$#";
  if (key.size() != 40) {
    throw InputError(std::string(what) + " is " + std::to_string(key.size()) +
                     " characters; a Z85 CURVE key has 40");
  }
  const auto bad = key.find_first_not_of(kAlphabet);
  if (bad != std::string_view::npos) {
    throw InputError(std::string(what) + " has '" + std::string(1, key[bad]) + "' at position " +
                     std::to_string(bad + 1) + ", which is not a Z85 character");
  }
}

CurveKeyPair CurveKeyPair::generate() {
  std::array<char, 41> pub{};
  std::array<char, 41> sec{};
  if (zmq_curve_keypair(pub.data(), sec.data()) != 0) {
    throw SystemError(std::string("cannot make a CURVE key pair: ") + zmq_strerror(zmq_errno()) +
                      " (is ZeroMQ built with libsodium?)");
  }
  return CurveKeyPair{pub.data(), sec.data()};
}

CurveKeyPair CurveKeyPair::fromSecret(std::string_view secretKey) {
  checkZ85Key(secretKey, "the secret key");
  const std::string secret(secretKey);
  std::array<char, 41> pub{};
  if (zmq_curve_public(pub.data(), secret.c_str()) != 0) {
    throw InputError(std::string("cannot derive the public key: ") + zmq_strerror(zmq_errno()));
  }
  return CurveKeyPair{pub.data(), secret};
}

}  // namespace knowteam::net
