#pragma once

#include <clingo.hh>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "knowteam/kb/Budget.hpp"

namespace knowteam::kb {

// Watches what clingo's grounder puts out and stops it once a step goes over its budget: it
// throws from inside clingo's callback, which makes Control::ground fail (clingo 5.4 has no
// other way to interrupt grounding). Registered on every Control; counts only while armed.
class GroundBudget : public Clingo::GroundProgramObserver {
 public:
  // Arms the budget for the grounding about to start. What the Control held before does not count
  // against it, also when the step grounds everything anew in one step; that takes at least
  // `atLeast`, however small the budget.
  void arm(const Budget& budget, std::chrono::milliseconds atLeast);
  void disarm();
  // A fresh Control starts counting from zero.
  void newControl();
  // Why the last armed grounding was stopped, if it was.
  const std::optional<std::string>& exceeded() const { return exceeded_; }
  std::uint64_t counted() const { return counted_; }  // what the Control holds

  void rule(bool choice, Clingo::AtomSpan head, Clingo::LiteralSpan body) override;
  void weight_rule(bool choice, Clingo::AtomSpan head, Clingo::weight_t lowerBound,
                   Clingo::WeightedLiteralSpan body) override;
  void output_atom(Clingo::Symbol symbol, Clingo::atom_t atom) override;

 private:
  void count();

  using Clock = std::chrono::steady_clock;
  bool armed_ = false;
  std::optional<std::uint64_t> limit_;
  std::uint64_t budgetRules_ = 0;
  std::optional<Clock::time_point> deadline_;
  std::chrono::milliseconds time_{0};
  std::uint64_t counted_ = 0;
  std::optional<std::string> exceeded_;
};

}  // namespace knowteam::kb
