#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "knowteam/dialogue/Identity.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::dialogue::test {

inline Peer peerOf(const Identity& identity, PeerRole role) {
  return Peer{identity.id, identity.name, identity.keys.publicKey, role};
}

// The atoms of the knowledge base's models, each model sorted, as text.
inline std::vector<std::vector<std::string>> models(kb::KnowledgeBase& kb) {
  std::vector<std::vector<std::string>> out;
  for (const auto& m : kb.solve().models) {
    std::vector<std::string> atoms;
    for (auto s : m.symbols) {
      atoms.push_back(s.to_string());
    }
    std::sort(atoms.begin(), atoms.end());
    out.push_back(std::move(atoms));
  }
  std::sort(out.begin(), out.end());
  return out;
}

inline bool holds(kb::KnowledgeBase& kb, const std::string& atom) {
  const auto ms = models(kb);
  return !ms.empty() && std::all_of(ms.begin(), ms.end(), [&](const auto& m) {
    return std::find(m.begin(), m.end(), atom) != m.end();
  });
}

}  // namespace knowteam::dialogue::test
