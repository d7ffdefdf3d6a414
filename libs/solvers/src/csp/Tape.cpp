#include "knowteam/solvers/csp/Tape.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace knowteam::solvers::csp {

namespace {

bool binary(Op op) {
  switch (op) {
    case Op::Add:
    case Op::Sub:
    case Op::Mul:
    case Op::Div:
    case Op::Pow:
    case Op::Min:
    case Op::Max:
      return true;
    default:
      return false;
  }
}

}  // namespace

Tape::Tape(const Term& root) {
  // Post-order over the DAG without recursion (terms built in loops can be deep).
  std::unordered_map<const TermNode*, std::uint32_t> slot;
  struct Frame {
    const TermNode* node;
    bool expanded;
  };
  std::vector<Frame> stack{{&root.node(), false}};
  while (!stack.empty()) {
    Frame frame = stack.back();
    stack.pop_back();
    if (slot.count(frame.node)) {
      continue;
    }
    const TermNode& n = *frame.node;
    if (!frame.expanded) {
      stack.push_back({frame.node, true});
      if (n.b) {
        stack.push_back({n.b.get(), false});
      }
      if (n.a) {
        stack.push_back({n.a.get(), false});
      }
      continue;
    }
    Instruction in{n.op};
    in.constant = n.constant;
    in.index = n.index;
    if (n.op != Op::Constant && n.op != Op::Variable) {
      if (!n.a || (binary(n.op) && !n.b)) {
        throw std::invalid_argument("csp::Tape: operation without its operands");
      }
      in.a = slot.at(n.a.get());
      in.b = binary(n.op) ? slot.at(n.b.get()) : 0;
    }
    if (n.op == Op::Variable) {
      variablesUsed_ = std::max(variablesUsed_, n.index + 1);
    }
    slot.emplace(frame.node, static_cast<std::uint32_t>(code_.size()));
    code_.push_back(in);
  }
  values_.resize(code_.size());
  adjoints_.resize(code_.size());
}

void Tape::forward(std::span<const double> x) {
  if (x.size() < variablesUsed_) {
    throw std::invalid_argument("csp::Tape: " + std::to_string(x.size()) +
                                " values for a term over " + std::to_string(variablesUsed_) +
                                " variables");
  }
  for (std::size_t i = 0; i < code_.size(); ++i) {
    const Instruction& in = code_[i];
    const double a = values_[in.a];
    const double b = values_[in.b];
    double& v = values_[i];
    switch (in.op) {
      case Op::Constant:
        v = in.constant;
        break;
      case Op::Variable:
        v = x[in.index];
        break;
      case Op::Add:
        v = a + b;
        break;
      case Op::Sub:
        v = a - b;
        break;
      case Op::Mul:
        v = a * b;
        break;
      case Op::Div:
        v = a / b;
        break;
      case Op::Neg:
        v = -a;
        break;
      case Op::Pow:
        v = std::pow(a, b);
        break;
      case Op::Sin:
        v = std::sin(a);
        break;
      case Op::Cos:
        v = std::cos(a);
        break;
      case Op::Exp:
        v = std::exp(a);
        break;
      case Op::Log:
        v = std::log(a);
        break;
      case Op::Sqrt:
        v = std::sqrt(a);
        break;
      case Op::Abs:
        v = std::fabs(a);
        break;
      case Op::Min:
        v = std::min(a, b);
        break;
      case Op::Max:
        v = std::max(a, b);
        break;
    }
  }
}

double Tape::value(std::span<const double> x) {
  forward(x);
  return values_.back();
}

double Tape::gradient(std::span<const double> x, std::span<double> gradient) {
  forward(x);
  std::fill(gradient.begin(), gradient.end(), 0.0);
  std::fill(adjoints_.begin(), adjoints_.end(), 0.0);
  adjoints_.back() = 1.0;
  for (std::size_t i = code_.size(); i-- > 0;) {
    const Instruction& in = code_[i];
    const double adj = adjoints_[i];
    if (adj == 0.0) {
      continue;
    }
    const double a = values_[in.a];
    const double b = values_[in.b];
    double& da = adjoints_[in.a];
    double& db = adjoints_[in.b];
    switch (in.op) {
      case Op::Constant:
        break;
      case Op::Variable:
        if (in.index < gradient.size()) {
          gradient[in.index] += adj;
        }
        break;
      case Op::Add:
        da += adj;
        db += adj;
        break;
      case Op::Sub:
        da += adj;
        db -= adj;
        break;
      case Op::Mul:
        da += adj * b;
        db += adj * a;
        break;
      case Op::Div:
        da += adj / b;
        db -= adj * a / (b * b);
        break;
      case Op::Neg:
        da -= adj;
        break;
      case Op::Pow:
        // d/da a^b = b a^(b-1); d/db a^b = a^b ln a, defined for a > 0 only.
        da += adj * b * std::pow(a, b - 1.0);
        if (a > 0.0) {
          db += adj * values_[i] * std::log(a);
        }
        break;
      case Op::Sin:
        da += adj * std::cos(a);
        break;
      case Op::Cos:
        da -= adj * std::sin(a);
        break;
      case Op::Exp:
        da += adj * values_[i];
        break;
      case Op::Log:
        da += adj / a;
        break;
      case Op::Sqrt:
        da += values_[i] > 0.0 ? adj * 0.5 / values_[i] : 0.0;
        break;
      case Op::Abs:
        da += a > 0.0 ? adj : (a < 0.0 ? -adj : 0.0);
        break;
      case Op::Min:
        (a <= b ? da : db) += adj;
        break;
      case Op::Max:
        (a >= b ? da : db) += adj;
        break;
    }
  }
  return values_.back();
}

}  // namespace knowteam::solvers::csp
