#pragma once

#include <clingo.hh>

#include <string>
#include <string_view>
#include <vector>

#include "knowteam/dialogue/ProgramMentions.hpp"
#include "knowteam/kb/IndexedModel.hpp"

namespace knowteam::dialogue {

// Taught rules made revocable: every rule and weak constraint gets the external `guard` in its
// body, declared in the same text. With the guard true the rules hold as written; set false, they
// take no part, which is how an Inform that turns out inconsistent is taken back (clingo cannot
// remove rules). Rewritten on clingo's AST, never on strings.
struct GuardedProgram {
  std::string text;                  // "#external guard. rule, guard. ..."
  std::vector<kb::Signature> heads;  // signatures the rules define
  // Every predicate every statement mentions, heads and bodies, statement by statement, for
  // access control (the guard itself is none of them).
  std::vector<Mention> mentions;
};

// Throws knowteam::InputError with clingo's message, line and column (naming `origin`) for syntax
// errors, and for what cannot be taught: #program, #external, #const, #script, #show, theory
// definitions and atoms, CSP literals, heuristics, edges and projections.
GuardedProgram guardProgram(std::string_view rules, Clingo::Symbol guard, std::string_view origin);

// What a caller may allow beyond rules: the knowledge-base console (a teacher's own session) keeps
// #external and #show statements as written; they declare atoms rather than make them true.
struct GuardOptions {
  bool allowExternals = false;
  bool allowShow = false;
};
GuardedProgram guardProgram(std::string_view rules, Clingo::Symbol guard, std::string_view origin,
                            const GuardOptions& options);

}  // namespace knowteam::dialogue
