#pragma once

#include <clingo.hh>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace knowteam::kb {

// An atom as a statement can define or read it: its predicate, and per argument the ground term
// it must be, or nullopt where the statement has something else there (a variable, arithmetic),
// which may be any term. Classical negation is left out: `p(1)` and `-p(1)` share a pattern, so
// the analysis errs on the side of "may interact".
struct AtomPattern {
  char const* name = "";  // interned by clingo
  std::vector<std::optional<Clingo::Symbol>> args;

  // True if some atom fits both patterns.
  bool mayMatch(const AtomPattern& other) const;
  // The pattern with the section's parameters (constants named like them) replaced by `args`.
  AtomPattern instantiated(const std::vector<Clingo::Symbol>& params,
                           const std::vector<Clingo::Symbol>& args) const;
};

// What one statement of a program can make true (`defines`: heads, head elements, #external
// declarations) and what it depends on (`reads`: body literals, conditions, aggregate elements,
// weak constraints, #minimize, the bodies of #external, #show, #heuristic...). `opaque`
// statements (#const, #script, theory atoms, CSP literals) may affect anything.
struct StatementDependencies {
  std::string section;  // the #program part the statement belongs to
  std::vector<Clingo::Symbol> params;
  std::vector<AtomPattern> defines;
  std::vector<AtomPattern> reads;
  bool opaque = false;
};

// The dependencies of every statement of `text` as Control::add(section, params, text) would
// take it (statements before any #program belong to `section`). Throws whatever clingo's parser
// throws for bad text; callers check the text first.
std::vector<StatementDependencies> programDependencies(std::string_view text,
                                                       const std::string& section,
                                                       const std::vector<std::string>& params);

}  // namespace knowteam::kb
