#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "knowteam/solvers/csp/Problem.hpp"

namespace knowteam::solvers::csp::detail {

// iRPROP- (Igel & Hüsken 2000): per-variable step sizes that grow while the gradient's sign holds
// and shrink when it flips; only the sign of the gradient is used, which suits the piecewise
// linear violation terms. Steps are clamped to the variables' domains.
class Rprop {
 public:
  // objective(x, gradient) returns f(x) and writes its gradient.
  using Objective = std::function<double(std::span<const double>, std::span<double>)>;
  // Called after each evaluation; returning true ends the run.
  using Stop = std::function<bool(double value, std::span<const double> x)>;

  explicit Rprop(const std::vector<Domain>& domains);

  // Minimises from x (modified in place) for at most `iterations` evaluations. Returns the number
  // of evaluations made.
  std::size_t minimise(const Objective& objective, std::vector<double>& x, std::size_t iterations,
                       const Stop& stop);

 private:
  const std::vector<Domain>& domains_;
  std::vector<double> gradient_;
  std::vector<double> previous_;
  std::vector<double> step_;
};

}  // namespace knowteam::solvers::csp::detail
