#pragma once

#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "knowteam/engine/model/Plan.hpp"
#include "knowteam/engine/model/Role.hpp"

namespace knowteam::engine {

// The question the engine asks when it expands a state (Alloc), repairs one (PReplace) or
// re-evaluates one (Adapt): which of the candidate plans (one plan, or a plantype's
// alternatives), and which task of it, should the agent take?
struct AllocationRequest {
  std::vector<const model::Plan*> candidates;
  const model::Role* role = nullptr;  // null: every task allowed
  // Entry points already succeeded, for plans that run already (TSuccess).
  std::map<const model::Plan*, std::vector<const model::EntryPoint*>> succeeded;
  // Failures of candidates in this context; a failed candidate is chosen only when no other is.
  std::map<model::ElementId, int> failures;
  std::function<bool(const model::Plan&)> conditionsHold;  // pre- and runtime condition
  std::function<double(const model::Plan&, const model::EntryPoint&)> utility;
};

struct Allocation {
  const model::Plan* plan = nullptr;
  const model::EntryPoint* entryPoint = nullptr;
  double utility = 0.0;
};

// Task allocation seam: the team issue puts a best-first search over partial assignments of the
// whole team here. nullopt: no valid allocation (NExpand).
class TaskAllocator {
 public:
  virtual ~TaskAllocator() = default;
  virtual std::optional<Allocation> allocate(const AllocationRequest& request) = 0;
};

// One agent alone: every (candidate, entry point) the role allows whose cardinalities one agent
// can satisfy, best utility first; ties go to model order.
class LocalTaskAllocator final : public TaskAllocator {
 public:
  std::optional<Allocation> allocate(const AllocationRequest& request) override;
};

}  // namespace knowteam::engine
