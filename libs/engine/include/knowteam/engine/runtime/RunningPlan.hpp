#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/core/Time.hpp"
#include "knowteam/engine/model/Model.hpp"
#include "knowteam/engine/runtime/Blackboard.hpp"
#include "knowteam/engine/runtime/PlanStatus.hpp"

namespace knowteam::engine {

class BehaviourRun;

// One node of the running-plan tree: an instance of a plan (with the entry point the agent took
// and the state it occupies) or of a behaviour. The tree instantiates the plan DAG: a plan used
// in two places runs as two nodes (thesis §3.1.4). Only the engine changes a node; conditions,
// monitors and tests read it.
class RunningPlan {
 public:
  enum class Kind { Plan, Behaviour };

  RunningPlan(Kind kind, RunningPlan* parent);
  ~RunningPlan();
  RunningPlan(const RunningPlan&) = delete;
  RunningPlan& operator=(const RunningPlan&) = delete;

  Kind kind() const { return kind_; }
  bool isBehaviour() const { return kind_ == Kind::Behaviour; }
  const model::Plan* plan() const { return plan_; }
  const model::Behaviour* behaviour() const { return behaviour_; }
  const model::AbstractPlan& abstractPlan() const;
  // The plantype this plan was chosen from, if any.
  const model::PlanType* planType() const { return planType_; }
  // The occurrence in the parent's state (behaviour configuration); null for the root.
  const model::AbstractPlanUse* use() const { return use_; }
  const model::EntryPoint* entryPoint() const { return entryPoint_; }
  const model::State* state() const { return state_; }
  PlanStatus status() const { return status_; }
  int failCount() const { return failCount_; }
  const RunningPlan* parent() const { return parent_; }
  const std::vector<std::unique_ptr<RunningPlan>>& children() const { return children_; }
  const Blackboard& blackboard() const { return *blackboard_; }
  const std::map<std::string, nlohmann::json>& parameters() const { return parameters_; }
  TimePoint stateEntered() const { return stateEntered_; }
  // Entry points of this plan whose success state the local agent reached (TSuccess).
  const std::set<const model::EntryPoint*>& succeededEntryPoints() const { return succeeded_; }
  double utility() const { return utility_; }
  // The agent holds no task of this plan: every entry point it may take is full (it waits, and
  // Adapt gives it one when room frees up).
  bool idle() const { return idle_; }
  // Preconditions of the transitions the agent passed in this plan: their constraints stay active
  // while the plan runs, even when the agent goes back (thesis §3.2.4). The plan's own (and a
  // behaviour's) pre- and runtime conditions are active implicitly.
  const std::vector<const model::Condition*>& activatedConditions() const { return activated_; }
  // "ServeMaster/Operate/Serve"
  std::string path() const;

 private:
  friend class Engine;
  friend class RuleBook;

  Kind kind_;
  RunningPlan* parent_;
  const model::Plan* plan_ = nullptr;
  const model::Behaviour* behaviour_ = nullptr;
  const model::PlanType* planType_ = nullptr;
  const model::AbstractPlanUse* use_ = nullptr;
  const model::EntryPoint* entryPoint_ = nullptr;
  const model::State* state_ = nullptr;
  PlanStatus status_ = PlanStatus::Running;
  int failCount_ = 0;
  std::vector<std::unique_ptr<RunningPlan>> children_;
  std::shared_ptr<Blackboard> blackboard_;
  std::map<std::string, nlohmann::json> parameters_;
  TimePoint stateEntered_{};
  TimePoint lastAdapt_{};
  std::set<const model::EntryPoint*> succeeded_;
  std::vector<const model::Condition*> activated_;
  double utility_ = 0.0;

  bool allocationNeeded_ = false;
  bool failHandlingNeeded_ = false;
  bool expansionFailed_ = false;
  bool postConditionAsserted_ = false;
  bool retired_ = false;  // handed its failure up; its parent replaces it
  // Failures of sub-plans of the current state, by abstract plan id: a replacement starts with
  // the count of the one it replaces, so that repairs escalate (PRedo -> PReplace -> PProp).
  std::map<model::ElementId, int> failedChildren_;
  std::unique_ptr<BehaviourRun> run_;

  // The team.
  bool idle_ = false;
  std::uint64_t teamEpoch_ = 0;     // the team composition this node's allocation was made for
  std::uint64_t observed_ = ~0ULL;  // the TeamObserver version its allocation was last checked at
  // Teammates assumed to have followed the agent into its current state (the optimistic Trans
  // assumption), until their own plan trees say otherwise.
  std::set<AgentId> expected_;
  // Disagreement of the observed allocation with the agent's own (conflict handling).
  bool disagreeing_ = false;
  TimePoint disagreeSince_{};
  std::vector<TimePoint> disagreements_;  // when disagreements began, recently (oscillation)
  TimePoint authoritySent_{};
};

}  // namespace knowteam::engine
