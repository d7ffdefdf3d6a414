#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/dialogue/Identity.hpp"
#include "knowteam/kb/IndexedModel.hpp"

namespace knowteam::dialogue {

// Who may do what to an agent's knowledge base. Identities are proven by the sealed acts, so the
// policy names peers by id.
//  - teachers (humans or teammates) may Inform any rules and give Commands;
//  - other teammates may Inform only rules whose heads are shared predicates ("at/2", "-at/2");
//  - every known peer may Query.
struct AccessPolicy {
  std::set<AgentId> teachers;
  std::set<std::string> sharedPredicates;

  // nullopt: allowed; otherwise the reason for the refusal.
  std::optional<std::string> checkInform(const Peer& from,
                                         const std::vector<kb::Signature>& heads) const;
  std::optional<std::string> checkCommand(const Peer& from) const;
  std::optional<std::string> checkQuery(const Peer& from) const;
};

// "name/arity", with a leading '-' for classically negated predicates.
std::string toString(const kb::Signature& signature);

}  // namespace knowteam::dialogue
