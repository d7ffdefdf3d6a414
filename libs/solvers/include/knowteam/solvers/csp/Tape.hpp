#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "knowteam/solvers/csp/Term.hpp"

namespace knowteam::solvers::csp {

// A term compiled into a flat list of instructions (shared sub-terms once), evaluated forward and
// differentiated in reverse mode: one gradient costs about as much as two evaluations, whatever
// the number of variables. Holds scratch buffers, so one Tape serves one thread.
class Tape {
 public:
  explicit Tape(const Term& root);

  // One more than the largest variable index the term uses (0 for a constant term).
  std::size_t variablesUsed() const { return variablesUsed_; }
  std::size_t size() const { return code_.size(); }

  double value(std::span<const double> x);
  // Returns the value and writes d(term)/dx_i into gradient (sized like x; zeroed first).
  double gradient(std::span<const double> x, std::span<double> gradient);

 private:
  struct Instruction {
    Op op;
    std::uint32_t a = 0;
    std::uint32_t b = 0;
    double constant = 0.0;
    std::size_t index = 0;
  };

  void forward(std::span<const double> x);

  std::vector<Instruction> code_;
  std::vector<double> values_;
  std::vector<double> adjoints_;
  std::size_t variablesUsed_ = 0;
};

}  // namespace knowteam::solvers::csp
