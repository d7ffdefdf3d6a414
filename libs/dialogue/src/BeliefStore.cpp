#include "knowteam/dialogue/BeliefStore.hpp"

namespace knowteam::dialogue {

BeliefStore::BeliefStore(Duration maxAge, SubjectOf subjectOf)
    : maxAge_(maxAge), subjectOf_(std::move(subjectOf)) {}

std::string BeliefStore::predicateAndFirstArgument(Clingo::Symbol literal) {
  if (literal.type() != Clingo::SymbolType::Function) {
    return literal.to_string();
  }
  // The sign is left out on purpose: -at(cup1, kitchen) and at(cup1, office) are about cup1.
  std::string subject =
      std::string(literal.name()) + "/" + std::to_string(literal.arguments().size());
  if (!literal.arguments().empty()) {
    subject += ":" + literal.arguments()[0].to_string();
  }
  return subject;
}

void BeliefStore::perceive(Clingo::Symbol literal, AgentId self, TimePoint time) {
  merge(Belief{literal, self, time, true});
}

void BeliefStore::told(Clingo::Symbol literal, AgentId source, TimePoint time) {
  merge(Belief{literal, source, time, false});
}

void BeliefStore::merge(Belief belief) {
  const std::string subject = subjectOf_(belief.literal);
  auto it = bySubject_.find(subject);
  if (it == bySubject_.end()) {
    bySubject_.emplace(subject, belief);
    return;
  }
  const Belief& known = it->second;
  const bool fresher = belief.time > known.time ||
                       (belief.time == known.time && belief.perceived && !known.perceived);
  if (fresher) {
    it->second = belief;
  }
}

std::vector<Belief> BeliefStore::current(TimePoint now) const {
  std::vector<Belief> out;
  for (const auto& [subject, belief] : bySubject_) {
    if (now - belief.time <= maxAge_) {
      out.push_back(belief);
    }
  }
  return out;
}

}  // namespace knowteam::dialogue
