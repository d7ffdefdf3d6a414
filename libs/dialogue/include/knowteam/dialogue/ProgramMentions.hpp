#pragma once

#include <clingo.hh>

#include <string_view>
#include <vector>

#include "knowteam/core/Error.hpp"
#include "knowteam/kb/IndexedModel.hpp"

namespace knowteam::dialogue {

// The kinds of statement that can be taught, named as the person who wrote them would.
enum class StatementKind { Fact, Rule, Constraint, WeakConstraint, Minimize };

// "fact", "rule", "constraint", "weak constraint", "#minimize/#maximize element".
const char* toString(StatementKind kind);

// One predicate a taught statement mentions as an atom: in its head (choice and disjunction
// elements, their conditions, head aggregates), in its body (literals, conditional literals,
// aggregate elements and their conditions) or in an optimisation statement. Access control checks
// these, because a body or a constraint changes the knowledge as much as a head does.
struct Mention {
  kb::Signature predicate;  // '-' (positive false) for classical negation
  StatementKind statement;
  Location where;  // the statement's origin:line:column
};

// The mentions of one statement, head before body, elements in the order of clingo's AST.
// Comparisons, arithmetic and function terms nested in arguments are no predicates; statements
// other than rules and optimisation statements mention nothing. Throws InputError naming `origin`
// for theory atoms, CSP literals and #disjoint, which name no predicate access control could check.
std::vector<Mention> mentionsOf(const Clingo::AST::Statement& statement, std::string_view origin);

}  // namespace knowteam::dialogue
