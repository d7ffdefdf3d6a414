#include "Rprop.hpp"

#include <algorithm>
#include <cmath>

namespace knowteam::solvers::csp::detail {

namespace {
constexpr double kGrow = 1.2;
constexpr double kShrink = 0.5;
}  // namespace

Rprop::Rprop(const std::vector<Domain>& domains)
    : domains_(domains),
      gradient_(domains.size()),
      previous_(domains.size()),
      step_(domains.size()) {}

std::size_t Rprop::minimise(const Objective& objective, std::vector<double>& x,
                            std::size_t iterations, const Stop& stop) {
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) {
    step_[i] = 0.1 * std::max(domains_[i].upper - domains_[i].lower, 1e-9);
    previous_[i] = 0.0;
  }
  std::size_t evaluations = 0;
  while (evaluations < iterations) {
    const double value = objective(x, gradient_);
    ++evaluations;
    if (!std::isfinite(value) || stop(value, x)) {
      break;
    }
    bool moved = false;
    for (std::size_t i = 0; i < n; ++i) {
      const double width = std::max(domains_[i].upper - domains_[i].lower, 1e-9);
      const double g = gradient_[i];
      const double sign = previous_[i] * g;
      if (sign > 0.0) {
        step_[i] = std::min(step_[i] * kGrow, width);
      } else if (sign < 0.0) {
        step_[i] = std::max(step_[i] * kShrink, width * 1e-12);
        previous_[i] = 0.0;  // iRPROP-: no step after a sign change
        continue;
      }
      previous_[i] = g;
      if (g == 0.0) {
        continue;
      }
      const double next =
          std::clamp(x[i] - (g > 0.0 ? step_[i] : -step_[i]), domains_[i].lower, domains_[i].upper);
      moved = moved || next != x[i];
      x[i] = next;
    }
    if (!moved) {
      bool tiny = true;
      for (std::size_t i = 0; i < n && tiny; ++i) {
        const double width = std::max(domains_[i].upper - domains_[i].lower, 1e-9);
        tiny = step_[i] <= width * 1e-11;
      }
      // Stuck: zero gradient everywhere, or at a boundary with steps shrunk to nothing.
      bool flat = std::all_of(gradient_.begin(), gradient_.begin() + static_cast<long>(n),
                              [](double g) { return g == 0.0; });
      if (tiny || flat) {
        break;
      }
    }
  }
  return evaluations;
}

}  // namespace knowteam::solvers::csp::detail
