#include "knowteam/solvers/csp/Formula.hpp"

namespace knowteam::solvers::csp {

namespace {
std::shared_ptr<FormulaNode> node(Formula::Kind kind) {
  auto n = std::make_shared<FormulaNode>();
  n->kind = kind;
  return n;
}

const char* symbol(Comparison c) {
  switch (c) {
    case Comparison::Less:
      return " < ";
    case Comparison::LessEqual:
      return " <= ";
    case Comparison::Greater:
      return " > ";
    case Comparison::GreaterEqual:
      return " >= ";
    case Comparison::Equal:
      return " = ";
    case Comparison::NotEqual:
      return " != ";
  }
  return " ? ";
}
}  // namespace

Formula Formula::truth(bool value) {
  return Formula(node(value ? Kind::True : Kind::False));
}

Formula Formula::compare(Comparison c, Term lhs, Term rhs) {
  auto n = node(Kind::Compare);
  n->comparison = c;
  n->lhs = std::move(lhs);
  n->rhs = std::move(rhs);
  return Formula(std::move(n));
}

Formula Formula::all(std::vector<Formula> parts) {
  if (parts.empty()) {
    return truth(true);
  }
  if (parts.size() == 1) {
    return parts.front();
  }
  auto n = node(Kind::And);
  n->parts = std::move(parts);
  return Formula(std::move(n));
}

Formula Formula::any(std::vector<Formula> parts) {
  if (parts.empty()) {
    return truth(false);
  }
  if (parts.size() == 1) {
    return parts.front();
  }
  auto n = node(Kind::Or);
  n->parts = std::move(parts);
  return Formula(std::move(n));
}

Formula::Kind Formula::kind() const {
  return node_->kind;
}
Comparison Formula::comparison() const {
  return node_->comparison;
}
const Term& Formula::lhs() const {
  return node_->lhs;
}
const Term& Formula::rhs() const {
  return node_->rhs;
}
const std::vector<Formula>& Formula::parts() const {
  return node_->parts;
}

std::string Formula::toString() const {
  switch (kind()) {
    case Kind::True:
      return "true";
    case Kind::False:
      return "false";
    case Kind::Compare:
      return lhs().toString() + symbol(comparison()) + rhs().toString();
    case Kind::Not:
      return "!(" + parts().front().toString() + ")";
    case Kind::And:
    case Kind::Or: {
      std::string out = "(";
      for (std::size_t i = 0; i < parts().size(); ++i) {
        out += (i ? (kind() == Kind::And ? " && " : " || ") : "") + parts()[i].toString();
      }
      return out + ")";
    }
  }
  return "?";
}

Formula operator&&(const Formula& a, const Formula& b) {
  return Formula::all({a, b});
}
Formula operator||(const Formula& a, const Formula& b) {
  return Formula::any({a, b});
}
Formula operator!(const Formula& a) {
  auto n = node(Formula::Kind::Not);
  n->parts = {a};
  return Formula(std::move(n));
}

Formula operator<(const Term& a, const Term& b) {
  return Formula::compare(Comparison::Less, a, b);
}
Formula operator<=(const Term& a, const Term& b) {
  return Formula::compare(Comparison::LessEqual, a, b);
}
Formula operator>(const Term& a, const Term& b) {
  return Formula::compare(Comparison::Greater, a, b);
}
Formula operator>=(const Term& a, const Term& b) {
  return Formula::compare(Comparison::GreaterEqual, a, b);
}
Formula equal(const Term& a, const Term& b) {
  return Formula::compare(Comparison::Equal, a, b);
}
Formula notEqual(const Term& a, const Term& b) {
  return Formula::compare(Comparison::NotEqual, a, b);
}
Formula implies(const Formula& a, const Formula& b) {
  return !a || b;
}

}  // namespace knowteam::solvers::csp
