#include "GroundBudget.hpp"

#include <algorithm>
#include <stdexcept>

namespace knowteam::kb {

void GroundBudget::arm(const Budget& budget, std::chrono::milliseconds atLeast) {
  armed_ = budget.groundRules || budget.groundTime;
  limit_.reset();
  if (budget.groundRules) {
    limit_ = *budget.groundRules + counted_;
    budgetRules_ = *budget.groundRules;
  }
  deadline_.reset();
  if (budget.groundTime) {
    time_ = std::max(*budget.groundTime, atLeast);
    deadline_ = Clock::now() + time_;
  }
  exceeded_.reset();
}

void GroundBudget::disarm() {
  armed_ = false;
}

void GroundBudget::newControl() {
  counted_ = 0;
}

void GroundBudget::count() {
  ++counted_;  // always: the size of what a Control holds is the base of the next budget
  if (!armed_) {
    return;
  }
  if (limit_ && counted_ > *limit_) {
    exceeded_ = "grounding it produces more than " + std::to_string(budgetRules_) +
                " rules and atoms (the budget of a request)";
  } else if (deadline_ && counted_ % 1024 == 0 && Clock::now() > *deadline_) {
    exceeded_ = "grounding it takes longer than " + std::to_string(time_.count()) +
                " ms (the budget of a request)";
  }
  if (exceeded_) {
    armed_ = false;  // clingo may call again while it unwinds
    throw std::runtime_error(*exceeded_);
  }
}

void GroundBudget::rule(bool, Clingo::AtomSpan, Clingo::LiteralSpan) {
  count();
}

void GroundBudget::weight_rule(bool, Clingo::AtomSpan, Clingo::weight_t,
                               Clingo::WeightedLiteralSpan) {
  count();
}

void GroundBudget::output_atom(Clingo::Symbol, Clingo::atom_t) {
  count();
}

}  // namespace knowteam::kb
