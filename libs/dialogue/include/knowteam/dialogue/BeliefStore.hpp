#pragma once

#include <clingo.hh>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/core/Time.hpp"

namespace knowteam::dialogue {

// One literal as somebody knew it at some time: provenance for knowledge-based cooperation.
struct Belief {
  Clingo::Symbol literal;
  AgentId source;
  TimePoint time;
  bool perceived = false;  // the agent's own perception, not something it was told
};

// Merges what an agent perceives with what teammates answer, keeping per subject only the
// freshest belief, and forgetting beliefs older than maxAge: a cup a teammate saw in the kitchen a
// minute ago loses to the cup this robot sees in the office now. The subject of a literal is its
// predicate and first argument by default (at(cup1, kitchen) and at(cup1, office) are about the
// same thing); at equal times a perception wins over an answer. Not thread-safe.
class BeliefStore {
 public:
  using SubjectOf = std::function<std::string(Clingo::Symbol)>;

  explicit BeliefStore(Duration maxAge, SubjectOf subjectOf = predicateAndFirstArgument);

  void perceive(Clingo::Symbol literal, AgentId self, TimePoint time);
  void told(Clingo::Symbol literal, AgentId source, TimePoint time);

  // The freshest valid belief per subject at `now`, sorted by subject.
  std::vector<Belief> current(TimePoint now) const;

  static std::string predicateAndFirstArgument(Clingo::Symbol literal);

 private:
  void merge(Belief belief);

  Duration maxAge_;
  SubjectOf subjectOf_;
  std::map<std::string, Belief> bySubject_;
};

}  // namespace knowteam::dialogue
