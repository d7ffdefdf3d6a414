#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace knowteam::solvers::csp {

// The operations a term is built from. Every one has a derivative (a subgradient where it has a
// kink: Abs, Min, Max), which is all the solver needs.
enum class Op : unsigned char {
  Constant,
  Variable,
  Add,
  Sub,
  Mul,
  Div,
  Neg,
  Pow,
  Sin,
  Cos,
  Exp,
  Log,
  Sqrt,
  Abs,
  Min,
  Max,
};

// One node of a term's DAG. Children are shared, so a sub-term used twice is one node.
struct TermNode {
  TermNode() = default;
  TermNode(const TermNode&) = delete;
  TermNode& operator=(const TermNode&) = delete;
  // Frees long chains (a sum built in a loop) iteratively instead of by deep recursion.
  ~TermNode();

  Op op = Op::Constant;
  double constant = 0.0;  // Op::Constant
  std::size_t index = 0;  // Op::Variable
  std::shared_ptr<const TermNode> a;
  std::shared_ptr<const TermNode> b;
};

// A real-valued expression over a problem's variables: an immutable DAG, cheap to copy.
// Built with ordinary C++ syntax:  Term d = sqrt(pow(x - y, 2.0) + pow(u - v, 2.0));
class Term {
 public:
  // Implicit on purpose, so that `x * 2.0 + 1.0` reads as it is written.
  Term(double constant);  // NOLINT(google-explicit-constructor)
  // The variable with this index in its Problem (Problem::addVariable hands them out).
  static Term variable(std::size_t index);

  const TermNode& node() const { return *node_; }
  const std::shared_ptr<const TermNode>& shared() const { return node_; }
  // Infix text, e.g. "((x0 - x1) * 2)", for logs and error messages.
  std::string toString() const;

  friend Term operator+(const Term& a, const Term& b);
  friend Term operator-(const Term& a, const Term& b);
  friend Term operator*(const Term& a, const Term& b);
  friend Term operator/(const Term& a, const Term& b);
  friend Term operator-(const Term& a);
  friend Term pow(const Term& base, const Term& exponent);
  friend Term sin(const Term& a);
  friend Term cos(const Term& a);
  friend Term exp(const Term& a);
  friend Term log(const Term& a);
  friend Term sqrt(const Term& a);
  friend Term abs(const Term& a);
  friend Term min(const Term& a, const Term& b);
  friend Term max(const Term& a, const Term& b);

 private:
  explicit Term(std::shared_ptr<const TermNode> node) : node_(std::move(node)) {}
  static Term make(Op op, const Term& a);
  static Term make(Op op, const Term& a, const Term& b);

  std::shared_ptr<const TermNode> node_;
};

// Declared here too so that they can be named (csp::sin, &csp::max), not only found by ADL.
Term pow(const Term& base, const Term& exponent);
Term sin(const Term& a);
Term cos(const Term& a);
Term exp(const Term& a);
Term log(const Term& a);
Term sqrt(const Term& a);
Term abs(const Term& a);
Term min(const Term& a, const Term& b);
Term max(const Term& a, const Term& b);

}  // namespace knowteam::solvers::csp
