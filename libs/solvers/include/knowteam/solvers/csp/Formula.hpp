#pragma once

#include <memory>
#include <string>
#include <vector>

#include "knowteam/solvers/csp/Term.hpp"

namespace knowteam::solvers::csp {

// The comparisons of a continuous non-linear CSP (thesis §3.2.5): f(x) ∘ 0 with
// ∘ ∈ {<, >, ≤, ≥, =, ≠}, written here as lhs ∘ rhs.
enum class Comparison : unsigned char { Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual };

struct FormulaNode;

// A propositional formula over comparisons of terms. Immutable and shared, like Term.
//   Formula f = (x <= y) && (pow(x, 2.0) + pow(y, 2.0) >= 1.0 || equal(x, 0.0));
class Formula {
 public:
  enum class Kind : unsigned char { True, False, Compare, And, Or, Not };

  static Formula truth(bool value);
  static Formula compare(Comparison c, Term lhs, Term rhs);
  static Formula all(std::vector<Formula> parts);  // empty: true
  static Formula any(std::vector<Formula> parts);  // empty: false

  Kind kind() const;
  Comparison comparison() const;              // Kind::Compare
  const Term& lhs() const;                    // Kind::Compare
  const Term& rhs() const;                    // Kind::Compare
  const std::vector<Formula>& parts() const;  // And, Or: the operands; Not: the one negated
  std::string toString() const;

  friend Formula operator&&(const Formula& a, const Formula& b);
  friend Formula operator||(const Formula& a, const Formula& b);
  friend Formula operator!(const Formula& a);

 private:
  explicit Formula(std::shared_ptr<const FormulaNode> node) : node_(std::move(node)) {}
  std::shared_ptr<const FormulaNode> node_;
};

Formula operator<(const Term& a, const Term& b);
Formula operator<=(const Term& a, const Term& b);
Formula operator>(const Term& a, const Term& b);
Formula operator>=(const Term& a, const Term& b);
// Named rather than == and != so that comparing terms never silently builds a formula.
Formula equal(const Term& a, const Term& b);
Formula notEqual(const Term& a, const Term& b);
Formula implies(const Formula& a, const Formula& b);

struct FormulaNode {
  Formula::Kind kind = Formula::Kind::True;
  Comparison comparison = Comparison::LessEqual;
  Term lhs{0.0};
  Term rhs{0.0};
  std::vector<Formula> parts;
};

}  // namespace knowteam::solvers::csp
