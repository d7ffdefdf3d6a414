#include "knowteam/dialogue/AccessPolicy.hpp"

namespace knowteam::dialogue {

std::string toString(const kb::Signature& signature) {
  return (signature.positive ? "" : "-") + std::string(signature.name) + "/" +
         std::to_string(signature.arity);
}

std::optional<std::string> AccessPolicy::checkInform(
    const Peer& from, const std::vector<kb::Signature>& heads) const {
  if (teachers.count(from.id)) {
    return std::nullopt;
  }
  if (from.role == PeerRole::Human) {
    return from.name + " may not teach this agent";
  }
  for (const auto& head : heads) {
    if (!sharedPredicates.count(toString(head))) {
      return "teammate " + from.name + " may not share " + toString(head) +
             " (shared predicates: " +
             [&] {
               std::string list;
               for (const auto& p : sharedPredicates) {
                 list += (list.empty() ? "" : ", ") + p;
               }
               return list.empty() ? std::string("none") : list;
             }() +
             ")";
    }
  }
  return std::nullopt;
}

std::optional<std::string> AccessPolicy::checkCommand(const Peer& from) const {
  if (teachers.count(from.id)) {
    return std::nullopt;
  }
  return from.name + " may not command this agent";
}

std::optional<std::string> AccessPolicy::checkQuery(const Peer&) const {
  return std::nullopt;
}

}  // namespace knowteam::dialogue
