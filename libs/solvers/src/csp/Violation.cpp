#include "knowteam/solvers/csp/Violation.hpp"

#include <vector>

namespace knowteam::solvers::csp {

namespace {

Comparison negate(Comparison c) {
  switch (c) {
    case Comparison::Less:
      return Comparison::GreaterEqual;
    case Comparison::LessEqual:
      return Comparison::Greater;
    case Comparison::Greater:
      return Comparison::LessEqual;
    case Comparison::GreaterEqual:
      return Comparison::Less;
    case Comparison::Equal:
      return Comparison::NotEqual;
    case Comparison::NotEqual:
      return Comparison::Equal;
  }
  return c;
}

Term compare(Comparison c, const Term& a, const Term& b, const ViolationOptions& o) {
  switch (c) {
    case Comparison::LessEqual:
      return max(0.0, a - b);
    case Comparison::Less:
      return max(0.0, a - b + o.margin);
    case Comparison::GreaterEqual:
      return max(0.0, b - a);
    case Comparison::Greater:
      return max(0.0, b - a + o.margin);
    case Comparison::Equal:
      return max(0.0, abs(a - b) - o.tolerance);
    case Comparison::NotEqual:
      return max(0.0, o.margin - abs(a - b));
  }
  return Term(0.0);
}

Term lower(const Formula& f, bool negated, const ViolationOptions& o) {
  using Kind = Formula::Kind;
  switch (f.kind()) {
    case Kind::True:
      return Term(negated ? 1.0 : 0.0);
    case Kind::False:
      return Term(negated ? 0.0 : 1.0);
    case Kind::Compare:
      return compare(negated ? negate(f.comparison()) : f.comparison(), f.lhs(), f.rhs(), o);
    case Kind::Not:
      return lower(f.parts().front(), !negated, o);
    case Kind::And:
    case Kind::Or: {
      // De Morgan: a negated conjunction is a disjunction of the negated parts.
      const bool conjunction = (f.kind() == Kind::And) != negated;
      Term result = lower(f.parts().front(), negated, o);
      for (std::size_t i = 1; i < f.parts().size(); ++i) {
        Term part = lower(f.parts()[i], negated, o);
        result = conjunction ? result + part : min(result, part);
      }
      return result;
    }
  }
  return Term(1.0);
}

}  // namespace

Term violation(const Formula& formula, const ViolationOptions& options) {
  return lower(formula, false, options);
}

}  // namespace knowteam::solvers::csp
