#pragma once

#include <optional>
#include <string>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/net/CurveKeyPair.hpp"

namespace knowteam::dialogue {

// Who an agent or a human is: an id, a readable name and a CURVE key pair (the same kind of keys
// `knowteam keys` makes). Speech acts are sealed with the secret key, so a receiver knows the
// sender by its public key; the id it claims must belong to that key.
struct Identity {
  AgentId id;
  std::string name;
  net::CurveKeyPair keys;

  // A fresh key pair; the id derived from the name (AgentId::fromName).
  static Identity generate(const std::string& name);
};

enum class PeerRole { Human, Teammate };
const char* toString(PeerRole role);

// Someone this agent knows: whose acts it can open and whom it can answer.
struct Peer {
  AgentId id;
  std::string name;
  std::string publicKey;  // Z85
  PeerRole role = PeerRole::Teammate;
};

// The peers an agent knows. Acts sealed by anyone else are dropped unread.
class Directory {
 public:
  // Throws InputError for a malformed key or an id or key that is already known.
  void add(Peer peer);
  const Peer* find(AgentId id) const;
  const Peer* findByKey(const std::string& publicKey) const;
  const std::vector<Peer>& peers() const { return peers_; }

 private:
  std::vector<Peer> peers_;
};

}  // namespace knowteam::dialogue
