#pragma once

#include <vector>

namespace knowteam::engine {

// The allocation without the look-ahead and without "idle only when full": a transportation
// problem between classes of identical agents and entry points, solved exactly as a min-cost
// flow (successive shortest paths). Its optimum is the upper end of the root's utility interval;
// when its solution is also a valid allocation, it is the optimal one.
struct TransportProblem {
  std::vector<int> classSize;              // agents per class
  std::vector<std::vector<double>> value;  // [class][entry point]; NaN: not allowed
  std::vector<int> minimum;                // per entry point, after successes
  std::vector<int> maximum;
};

struct TransportSolution {
  bool feasible = false;  // every minimum can be met
  double value = 0.0;
  std::vector<std::vector<int>> count;  // [class][entry point]; the rest idle
};

TransportSolution solveTransport(const TransportProblem& problem);

}  // namespace knowteam::engine
