#pragma once

#include <string>
#include <string_view>

namespace knowteam::net {

// A CURVE key pair in Z85 text (40 characters each), as ZeroMQ takes it. The secret key is
// secret: whoever holds a team's pair can read and send the team's traffic.
struct CurveKeyPair {
  std::string publicKey;
  std::string secretKey;

  // Needs ZeroMQ built with libsodium (Debian's is); throws SystemError otherwise.
  static CurveKeyPair generate();
  // Derives the public key; throws InputError when `secretKey` is no Z85 CURVE key.
  static CurveKeyPair fromSecret(std::string_view secretKey);
};

// Throws InputError saying `what` is not a 40-character Z85 key.
void checkZ85Key(std::string_view key, std::string_view what);

}  // namespace knowteam::net
