#include <algorithm>

#include "knowteam/engine/allocation/TaskAllocator.hpp"

namespace knowteam::engine {

namespace {

// One agent on `chosen`: every entry point must reach its minimum cardinality with that agent
// and the successes already recorded, and `chosen` must admit one more agent.
bool cardinalitiesHold(const model::Plan& plan, const model::EntryPoint& chosen,
                       const std::vector<const model::EntryPoint*>& succeeded) {
  if (chosen.maxCardinality < 1) {
    return false;
  }
  for (const auto& ep : plan.entryPoints) {
    const int agents = &ep == &chosen ? 1 : 0;
    const int successes = static_cast<int>(std::count(succeeded.begin(), succeeded.end(), &ep));
    if (agents + successes < ep.minCardinality) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::optional<Allocation> LocalTaskAllocator::allocate(const AllocationRequest& request) {
  std::optional<Allocation> best;
  bool bestFailed = false;
  for (const auto* plan : request.candidates) {
    if (plan == nullptr || (request.conditionsHold && !request.conditionsHold(*plan))) {
      continue;
    }
    const auto failures = request.failures.find(plan->id);
    const bool failed = failures != request.failures.end() && failures->second > 0;
    const auto succeeded = request.succeeded.find(plan);
    const std::vector<const model::EntryPoint*> none;
    const auto& done = succeeded == request.succeeded.end() ? none : succeeded->second;
    for (const auto& ep : plan->entryPoints) {
      if (ep.task == nullptr || ep.state == nullptr) {
        continue;
      }
      if (request.role != nullptr && !request.role->allows(ep.task)) {
        continue;
      }
      if (!cardinalitiesHold(*plan, ep, done)) {
        continue;
      }
      const double u = request.utility ? request.utility(*plan, ep) : 0.0;
      // A candidate that failed here loses against any that did not, whatever the utility.
      const bool better =
          !best || (bestFailed && !failed) || (bestFailed == failed && u > best->utility);
      if (better) {
        best = Allocation{plan, &ep, u};
        bestFailed = failed;
      }
    }
  }
  return best;
}

}  // namespace knowteam::engine
