#include "knowteam/dialogue/AccessPolicy.hpp"

namespace knowteam::dialogue {

namespace {

std::string listOf(const std::set<std::string>& predicates) {
  std::string list;
  for (const auto& p : predicates) {
    list += (list.empty() ? "" : ", ") + p;
  }
  return list.empty() ? std::string("none") : list;
}

std::string refusal(const Peer& from, const Mention& mention, const std::set<std::string>& shared) {
  const std::string where = mention.where.empty()
                                ? std::string()
                                : std::string("in the ") + toString(mention.statement) + " at " +
                                      mention.where.toString() + "; ";
  return "teammate " + from.name + " may not share " + toString(mention.predicate) + " (" + where +
         "shared predicates: " + listOf(shared) + ")";
}

}  // namespace

std::string toString(const kb::Signature& signature) {
  return (signature.positive ? "" : "-") + std::string(signature.name) + "/" +
         std::to_string(signature.arity);
}

std::optional<std::string> AccessPolicy::checkInform(const Peer& from,
                                                     const GuardedProgram& program) const {
  return checkMentions(from, program.mentions);
}

std::optional<std::string> AccessPolicy::checkFacts(const Peer& from,
                                                    const std::vector<kb::Signature>& facts) const {
  std::vector<Mention> mentions;
  for (const auto& fact : facts) {
    mentions.push_back(Mention{fact, StatementKind::Fact, Location()});
  }
  return checkMentions(from, mentions);
}

std::optional<std::string> AccessPolicy::checkMentions(const Peer& from,
                                                       const std::vector<Mention>& mentions) const {
  if (teachers.count(from.id)) {
    return std::nullopt;
  }
  if (from.role == PeerRole::Human) {
    return from.name + " may not teach this agent";
  }
  for (const auto& mention : mentions) {
    if (!sharedPredicates.count(toString(mention.predicate))) {
      return refusal(from, mention, sharedPredicates);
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
