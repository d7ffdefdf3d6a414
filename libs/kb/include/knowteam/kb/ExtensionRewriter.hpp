#pragma once

#include <clingo.hh>

#include <string>
#include <string_view>
#include <vector>

#include "knowteam/kb/IndexedModel.hpp"
#include "knowteam/kb/Query.hpp"

namespace knowteam::kb {

// An extension query's rules after thesis Algorithm 1: section `query<N>`, guard `extQuery<N>`,
// every head literal encapsulated as `query<N>(lit)` wherever it occurs, the guard in every body,
// and one capturing rule `query<N>(p(X1,..)) :- p(X1,..), extQuery<N>.` per head signature.
struct RewrittenQuery {
  std::string section;                          // "query<N>"
  Clingo::Symbol guard;                         // extQuery<N>
  std::vector<Signature> heads;                 // head signatures, in capturing-rule order
  std::vector<Clingo::AST::Statement> program;  // #program, #external, rules, capturing rules

  // The program in clingo syntax, one statement a line.
  std::string text() const;
  // The literal inside `query<N>(lit)`, or nullopt for atoms of other sections.
  std::optional<Clingo::Symbol> unwrap(Clingo::Symbol atom) const;
};

// Signatures of the atoms a rule's head defines (theory atoms are left out).
std::vector<Signature> headSignatures(const Clingo::AST::Rule& rule);

// Rewrites `rules` (clingo syntax) on clingo's AST. Throws knowteam::InputError with clingo's
// message and line/column for syntax errors, and for statements a query cannot hold (#program,
// #external, #const, #script, theory atoms, CSP literals, heuristics, edges, projections).
// #show statements are dropped: a query must not change what the rest of the base shows.
RewrittenQuery rewriteExtensionQuery(std::string_view rules, QueryId id,
                                     std::string_view origin = "<query>");

}  // namespace knowteam::kb
