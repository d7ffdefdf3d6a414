#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/engine/model/Plan.hpp"
#include "knowteam/engine/model/Role.hpp"

namespace knowteam::engine {

// An agent in the context of an allocation: the agents in the parent's state (all live agents
// for the master plan).
struct AgentInContext {
  AgentId id;
  const model::Role* role = nullptr;  // null and mayWork: the model has no roles, any task
  bool mayWork = true;                // false: the agent has no role and takes no task
  // Where it is now in this context, for the similarity summand.
  const model::Plan* currentPlan = nullptr;
  const model::EntryPoint* currentEntryPoint = nullptr;
};

// The question the engine asks when it expands a state (Alloc), repairs one (PReplace) or
// re-evaluates one (Adapt): which of the candidate plans (one plan, or a plantype's
// alternatives), and which agent on which of its entry points?
struct AllocationRequest {
  std::vector<const model::Plan*> candidates;
  std::vector<AgentInContext> agents;  // id order; the local agent among them
  AgentId self;
  // Entry points already succeeded in the team, one element per success (TSuccess): they count
  // towards minimum cardinalities.
  std::map<const model::Plan*, std::vector<const model::EntryPoint*>> succeeded;
  // Failures of candidates in this context; a failed candidate is chosen only when no other is.
  std::map<model::ElementId, int> failures;
  std::function<bool(const model::Plan&)> conditionsHold;  // pre- and runtime condition
  // Domain summands for one agent on one entry point; the allocator adds priority and
  // similarity (thesis §3.4.3).
  std::function<double(const model::Plan&, const model::EntryPoint&, const AgentInContext&)>
      domainUtility;
  double priorityWeight = 1.0;
  double similarityWeight = 0.1;
  // Whether `agents` on `entryPoint` can run what its initial state holds (the allocation one
  // level down); null: always. Asked of every entry point that gets agents, so every agent
  // with the same view backtracks alike.
  std::function<bool(const model::Plan&, const model::EntryPoint&, const std::vector<AgentId>&)>
      expandable;
  // Solve the transportation relaxation first (BestFirstTaskAllocator); false: search only.
  bool relaxFirst = true;
  // Search nodes per candidate before the best-first search gives way to a depth-first dive.
  std::size_t nodeBudget = 20000;
};

struct Allocation {
  const model::Plan* plan = nullptr;
  const model::EntryPoint* entryPoint = nullptr;  // the local agent's; null: it idles
  double utility = 0.0;
  // Every agent of the request, in its order; null: idle.
  std::vector<std::pair<AgentId, const model::EntryPoint*>> assignment;
  std::size_t nodes = 0;  // search nodes expanded
  bool optimal = true;    // false: the node budget ran out and a dive found this one
  std::vector<AgentId> agentsOn(const model::EntryPoint* ep) const;
};

// The task allocation seam (thesis §3.4.3). nullopt: no valid allocation (NExpand).
class TaskAllocator {
 public:
  virtual ~TaskAllocator() = default;
  virtual std::optional<Allocation> allocate(const AllocationRequest& request) = 0;
};

// The rules an allocation obeys, shared by the search and its tests: every agent with a task is
// on an entry point its role allows and none exceeds its maximum cardinality; agents plus
// successes reach every minimum cardinality; an agent idles only when the entry points it may
// take are all full (an agent that may take none makes every assignment invalid).
bool isValidAssignment(const AllocationRequest& request, const model::Plan& plan,
                       const std::vector<const model::EntryPoint*>& assignment);
// U = sum over agents with a task of (w_pri * priority of its role for the task + domain
// summands + w_sim if it keeps the entry point it holds now).
double assignmentUtility(const AllocationRequest& request, const model::Plan& plan,
                         const std::vector<const model::EntryPoint*>& assignment);

// Best-first search over partial assignments with interval utilities (thesis §3.4.3). The
// root's interval ends at the exact optimum of the transportation relaxation (classes of
// identical agents to entry points, as a min-cost flow); when that optimum is itself a valid
// allocation whose entry points expand, it is returned at once (large teams: 100 agents, 10
// tasks in well under a millisecond). Otherwise a node's upper bound is its utility so far plus
// each unassigned agent's best contribution on an entry point with room, less the least the
// cardinalities must cost; the first complete node taken off the queue is optimal. Identical
// agents (same role, same place, same contributions) are assigned in canonical order only.
// Complete assignments whose entry points cannot be expanded (request.expandable) are skipped,
// so the search backtracks to the next best. Ties: higher bound, then deeper, then earlier
// (entry points in model order, better first), so agents with the same view agree. Beyond
// AllocationRequest::nodeBudget it returns the first valid allocation of a depth-first dive along
// the best bounds (Allocation::optimal false): still deterministic, still valid.
class BestFirstTaskAllocator final : public TaskAllocator {
 public:
  std::optional<Allocation> allocate(const AllocationRequest& request) override;
};

}  // namespace knowteam::engine
