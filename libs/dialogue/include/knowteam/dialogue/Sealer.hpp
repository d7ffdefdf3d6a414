#pragma once

#include <capnp/message.h>

#include <string>

#include "knowteam/dialogue/Identity.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"
#include "knowteam/dialogue/schemas/SpeechAct.capnp.h"

namespace knowteam::dialogue {

// Seals a speech act for one receiver (libsodium crypto_box: X25519 + XSalsa20-Poly1305 under a
// random nonce), so that only the receiver can read it and the receiver knows who wrote it.
void seal(const SpeechAct& act, const Identity& sender, const std::string& receiverPublicKey,
          capnp::MessageBuilder& out);

struct Opened {
  std::string senderKey;  // Z85: proven by opening the box
  SpeechAct act;
};

// Opens a sealed act meant for `receiver`. Throws InputError when it is for someone else, was
// altered, or was not sealed by the holder of the sender key it names.
Opened open(schema::SealedAct::Reader sealed, const Identity& receiver);

}  // namespace knowteam::dialogue
