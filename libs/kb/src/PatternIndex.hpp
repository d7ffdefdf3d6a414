#pragma once

#include <clingo.hh>

#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "knowteam/kb/ProgramDependencies.hpp"

namespace knowteam::kb {

// Atom patterns of the statements grounded so far: what they read, or what they define.
// clingo instantiates a rule once, with the atoms known when it is grounded, and an atom that an
// earlier step could define is closed (defining it again is refused, or silently false when its
// earlier rules were simplified away); so a new step on its own gives the same models as grounding
// the whole program in one step unless it may define an atom that earlier statements read or
// define.
class PatternIndex {
 public:
  void add(const AtomPattern& pattern);
  void addOpaque() { opaque_ = true; }
  bool opaque() const { return opaque_; }
  // True if some atom fits `pattern` and one of the patterns added.
  bool mayMatch(const AtomPattern& pattern) const;
  void clear();

 private:
  struct Key {
    char const* name;
    std::size_t arity;
    friend bool operator==(const Key&, const Key&) = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept;
  };
  struct Reads {
    bool any = false;                           // a pattern with every argument open
    std::unordered_set<Clingo::Symbol> ground;  // atoms named in full
    std::vector<AtomPattern> partial;           // patterns with some arguments open
  };
  // More distinct partial patterns of one predicate than this count as all of its atoms: the
  // check stays cheap and errs only towards grounding in one step.
  static constexpr std::size_t kMaxPartial = 64;

  std::unordered_map<Key, Reads, KeyHash> byPredicate_;
  bool opaque_ = false;
};

}  // namespace knowteam::kb
