#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "knowteam/solvers/csp/Formula.hpp"
#include "knowteam/solvers/csp/Term.hpp"

namespace knowteam::solvers::csp {

// Reads constraints written as text, the "CSP expression" formalism of plan conditions:
//
//   formula    := or
//   or         := and { "||" and }
//   and        := not { "&&" not }
//   not        := "!" not | "(" formula ")" | "true" | "false" | comparison
//   comparison := term ("<" | "<=" | ">" | ">=" | "==" | "!=") term
//   term       := product { ("+" | "-") product }
//   product    := unary { ("*" | "/") unary }
//   unary      := "-" unary | power
//   power      := primary [ "^" unary ]            (right-associative)
//   primary    := number | name | function "(" term { "," term } ")" | "(" term ")"
//   function   := sin cos exp log sqrt abs (one argument) | min max pow (two)
//
// e.g. "(x - 3)^2 + y^2 <= 4 && (x > 1 || y < -1)". Names are resolved through `variables`.
// Errors throw knowteam::InputError naming `origin`, the line and column, and what was expected.
class ExpressionParser {
 public:
  using Resolver = std::function<std::optional<Term>(std::string_view name)>;

  explicit ExpressionParser(Resolver variables) : variables_(std::move(variables)) {}
  explicit ExpressionParser(const std::map<std::string, Term, std::less<>>& variables);

  Formula parseFormula(std::string_view text, std::string_view origin = "<expression>") const;
  Term parseTerm(std::string_view text, std::string_view origin = "<expression>") const;

 private:
  Resolver variables_;
};

}  // namespace knowteam::solvers::csp
