#include "knowteam/dialogue/Identity.hpp"

#include "knowteam/core/Error.hpp"

namespace knowteam::dialogue {

Identity Identity::generate(const std::string& name) {
  return Identity{AgentId::fromName(name), name, net::CurveKeyPair::generate()};
}

const char* toString(PeerRole role) {
  return role == PeerRole::Human ? "human" : "teammate";
}

void Directory::add(Peer peer) {
  net::checkZ85Key(peer.publicKey, "public key of " + peer.name);
  if (find(peer.id) != nullptr) {
    throw InputError("peer id " + peer.id.toString() + " is already known",
                     Location::ofElement(peer.name));
  }
  if (findByKey(peer.publicKey) != nullptr) {
    throw InputError("public key is already known as " + findByKey(peer.publicKey)->name,
                     Location::ofElement(peer.name));
  }
  peers_.push_back(std::move(peer));
}

const Peer* Directory::find(AgentId id) const {
  for (const auto& p : peers_) {
    if (p.id == id) {
      return &p;
    }
  }
  return nullptr;
}

const Peer* Directory::findByKey(const std::string& publicKey) const {
  for (const auto& p : peers_) {
    if (p.publicKey == publicKey) {
      return &p;
    }
  }
  return nullptr;
}

}  // namespace knowteam::dialogue
