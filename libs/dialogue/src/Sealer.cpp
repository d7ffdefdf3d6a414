#include "knowteam/dialogue/Sealer.hpp"

#include <zmq.h>

#include <array>
#include <cstring>
#include <sodium.h>

#include "knowteam/core/Error.hpp"

namespace knowteam::dialogue {

namespace {

using Key = std::array<unsigned char, 32>;

Key decodeKey(const std::string& z85, const char* what) {
  net::checkZ85Key(z85, what);
  Key key{};
  if (zmq_z85_decode(key.data(), z85.c_str()) == nullptr) {
    throw InputError(std::string(what) + " is not a Z85 key");
  }
  return key;
}

std::string encodeKey(const unsigned char* key) {
  char text[41] = {};
  zmq_z85_encode(text, key, 32);
  return text;
}

void initSodium() {
  if (sodium_init() < 0) {
    throw SystemError("libsodium could not be initialised");
  }
}

}  // namespace

void seal(const SpeechAct& act, const Identity& sender, const std::string& receiverPublicKey,
          capnp::MessageBuilder& out) {
  initSodium();
  const Key senderSecret = decodeKey(sender.keys.secretKey, "sender secret key");
  const Key senderPublic = decodeKey(sender.keys.publicKey, "sender public key");
  const Key receiverPublic = decodeKey(receiverPublicKey, "receiver public key");
  const std::vector<std::byte> plain = encode(act);

  std::array<unsigned char, crypto_box_NONCEBYTES> nonce{};
  randombytes_buf(nonce.data(), nonce.size());
  std::vector<unsigned char> box(plain.size() + crypto_box_MACBYTES);
  if (crypto_box_easy(box.data(), reinterpret_cast<const unsigned char*>(plain.data()),
                      plain.size(), nonce.data(), receiverPublic.data(),
                      senderSecret.data()) != 0) {
    throw InputError("cannot seal for receiver key " + receiverPublicKey);
  }
  auto root = out.initRoot<schema::SealedAct>();
  root.setSenderKey(kj::arrayPtr(reinterpret_cast<const kj::byte*>(senderPublic.data()), 32));
  root.setReceiverKey(kj::arrayPtr(reinterpret_cast<const kj::byte*>(receiverPublic.data()), 32));
  root.setNonce(kj::arrayPtr(reinterpret_cast<const kj::byte*>(nonce.data()), nonce.size()));
  root.setBox(kj::arrayPtr(reinterpret_cast<const kj::byte*>(box.data()), box.size()));
}

Opened open(schema::SealedAct::Reader sealed, const Identity& receiver) {
  initSodium();
  const auto senderKey = sealed.getSenderKey();
  const auto receiverKey = sealed.getReceiverKey();
  const auto nonce = sealed.getNonce();
  const auto box = sealed.getBox();
  if (senderKey.size() != 32 || receiverKey.size() != 32 || nonce.size() != crypto_box_NONCEBYTES ||
      box.size() < crypto_box_MACBYTES) {
    throw InputError("sealed speech act with malformed keys, nonce or box");
  }
  const Key mine = decodeKey(receiver.keys.publicKey, "receiver public key");
  if (std::memcmp(receiverKey.begin(), mine.data(), 32) != 0) {
    throw InputError("sealed speech act is for another receiver");
  }
  const Key secret = decodeKey(receiver.keys.secretKey, "receiver secret key");
  std::vector<unsigned char> plain(box.size() - crypto_box_MACBYTES);
  if (crypto_box_open_easy(plain.data(), box.begin(), box.size(), nonce.begin(), senderKey.begin(),
                           secret.data()) != 0) {
    throw InputError("sealed speech act does not open: altered, or not from its sender key");
  }
  Opened opened;
  opened.senderKey = encodeKey(senderKey.begin());
  opened.act = decode(std::span(reinterpret_cast<const std::byte*>(plain.data()), plain.size()));
  return opened;
}

}  // namespace knowteam::dialogue
