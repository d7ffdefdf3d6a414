#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/dialogue/GuardedProgram.hpp"
#include "knowteam/dialogue/Identity.hpp"
#include "knowteam/kb/IndexedModel.hpp"

namespace knowteam::dialogue {

// Who may do what to an agent's knowledge base. Identities are proven by the sealed acts, so the
// policy names peers by id.
//  - teachers (humans or teammates) may Inform any rules and give Commands;
//  - other teammates may Inform only statements (facts, rules, constraints, weak constraints,
//    #minimize) that mention, in heads and bodies alike, nothing but shared predicates ("at/2",
//    "-at/2"): a constraint or a body over a private predicate changes the knowledge as much as a
//    head does;
//  - humans who are no teachers may not Inform;
//  - every known peer may Query.
struct AccessPolicy {
  std::set<AgentId> teachers;
  std::set<std::string> sharedPredicates;

  // nullopt: allowed; otherwise the reason for the refusal, naming the first mention of a predicate
  // that is not shared, the kind of statement and where it is (origin:line:column).
  std::optional<std::string> checkInform(const Peer& from, const GuardedProgram& program) const;
  // For callers that parsed facts themselves (the service robots' sightings): a fact mentions only
  // its head.
  std::optional<std::string> checkFacts(const Peer& from,
                                        const std::vector<kb::Signature>& facts) const;
  std::optional<std::string> checkCommand(const Peer& from) const;
  std::optional<std::string> checkQuery(const Peer& from) const;

 private:
  std::optional<std::string> checkMentions(const Peer& from,
                                           const std::vector<Mention>& mentions) const;
};

// "name/arity", with a leading '-' for classically negated predicates.
std::string toString(const kb::Signature& signature);

}  // namespace knowteam::dialogue
