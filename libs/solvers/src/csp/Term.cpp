#include "knowteam/solvers/csp/Term.hpp"

#include <sstream>
#include <vector>

namespace knowteam::solvers::csp {

TermNode::~TermNode() {
  std::vector<std::shared_ptr<const TermNode>> pending;
  const auto release = [&pending](std::shared_ptr<const TermNode>& child) {
    if (child && child.use_count() == 1) {
      pending.push_back(std::move(child));
    }
    child.reset();
  };
  release(a);
  release(b);
  while (!pending.empty()) {
    std::shared_ptr<const TermNode> node = std::move(pending.back());
    pending.pop_back();
    // We hold the last reference, and every node is created non-const by make_shared, so taking
    // its children before it dies is safe; its own destructor then finds nothing left to free.
    auto& n = const_cast<TermNode&>(*node);
    release(n.a);
    release(n.b);
  }
}

Term::Term(double constant) {
  auto node = std::make_shared<TermNode>();
  node->op = Op::Constant;
  node->constant = constant;
  node_ = std::move(node);
}

Term Term::variable(std::size_t index) {
  auto node = std::make_shared<TermNode>();
  node->op = Op::Variable;
  node->index = index;
  return Term(std::move(node));
}

Term Term::make(Op op, const Term& a) {
  auto node = std::make_shared<TermNode>();
  node->op = op;
  node->a = a.node_;
  return Term(std::move(node));
}

Term Term::make(Op op, const Term& a, const Term& b) {
  auto node = std::make_shared<TermNode>();
  node->op = op;
  node->a = a.node_;
  node->b = b.node_;
  return Term(std::move(node));
}

Term operator+(const Term& a, const Term& b) {
  return Term::make(Op::Add, a, b);
}
Term operator-(const Term& a, const Term& b) {
  return Term::make(Op::Sub, a, b);
}
Term operator*(const Term& a, const Term& b) {
  return Term::make(Op::Mul, a, b);
}
Term operator/(const Term& a, const Term& b) {
  return Term::make(Op::Div, a, b);
}
Term operator-(const Term& a) {
  return Term::make(Op::Neg, a);
}
Term pow(const Term& base, const Term& exponent) {
  return Term::make(Op::Pow, base, exponent);
}
Term sin(const Term& a) {
  return Term::make(Op::Sin, a);
}
Term cos(const Term& a) {
  return Term::make(Op::Cos, a);
}
Term exp(const Term& a) {
  return Term::make(Op::Exp, a);
}
Term log(const Term& a) {
  return Term::make(Op::Log, a);
}
Term sqrt(const Term& a) {
  return Term::make(Op::Sqrt, a);
}
Term abs(const Term& a) {
  return Term::make(Op::Abs, a);
}
Term min(const Term& a, const Term& b) {
  return Term::make(Op::Min, a, b);
}
Term max(const Term& a, const Term& b) {
  return Term::make(Op::Max, a, b);
}

namespace {

const char* infix(Op op) {
  switch (op) {
    case Op::Add:
      return " + ";
    case Op::Sub:
      return " - ";
    case Op::Mul:
      return " * ";
    case Op::Div:
      return " / ";
    default:
      return nullptr;
  }
}

const char* function(Op op) {
  switch (op) {
    case Op::Pow:
      return "pow";
    case Op::Sin:
      return "sin";
    case Op::Cos:
      return "cos";
    case Op::Exp:
      return "exp";
    case Op::Log:
      return "log";
    case Op::Sqrt:
      return "sqrt";
    case Op::Abs:
      return "abs";
    case Op::Min:
      return "min";
    case Op::Max:
      return "max";
    default:
      return nullptr;
  }
}

void print(std::ostream& os, const TermNode& n) {
  switch (n.op) {
    case Op::Constant:
      os << n.constant;
      return;
    case Op::Variable:
      os << 'x' << n.index;
      return;
    case Op::Neg:
      os << "-(";
      print(os, *n.a);
      os << ')';
      return;
    default:
      break;
  }
  if (const char* op = infix(n.op)) {
    os << '(';
    print(os, *n.a);
    os << op;
    print(os, *n.b);
    os << ')';
    return;
  }
  os << function(n.op) << '(';
  print(os, *n.a);
  if (n.b) {
    os << ", ";
    print(os, *n.b);
  }
  os << ')';
}

}  // namespace

std::string Term::toString() const {
  std::ostringstream os;
  print(os, *node_);
  return os.str();
}

}  // namespace knowteam::solvers::csp
