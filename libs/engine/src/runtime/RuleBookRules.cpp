// The rule book's rules (thesis §3.4.2): what each of them checks and does to a plan or behaviour
// node.
#include <algorithm>
#include <set>

#include "BehaviourRun.hpp"
#include "RuleBook.hpp"

namespace knowteam::engine {

// The rules of a plan node in priority order; the first that applies wins.
bool RuleBook::applyPlanRule(RunningPlan& p) {
  if (p.retired_) {
    return false;
  }
  updatePlanStatus(p);
  if (p.idle_) {
    return false;  // its parent's Adapt gives it a task when one has room
  }
  return tSuccess(p) || transitions(p, true) || transitions(p, false) || alloc(p) || adapt(p) ||
         pTopFail(p) || pRedo(p) || pAbort(p) || pReplace(p) || pProp(p) || nExpand(p);
}

bool RuleBook::applyBehaviourRule(RunningPlan& b) {
  if (b.retired_) {
    return false;
  }
  return bSuccess(b) || bStart(b) || bAbort(b) || bRedo(b) || bProp(b);
}

// ---------------------------------------------------------------------------------------------
// Operational rules

bool RuleBook::tSuccess(RunningPlan& p) {
  if (p.state_ == nullptr || p.state_->kind != model::StateKind::Success ||
      p.entryPoint_ == nullptr || p.succeeded_.count(p.entryPoint_) > 0) {
    return false;
  }
  p.succeeded_.insert(p.entryPoint_);
  updatePlanStatus(p);
  log(Rule::TSuccess, p,
      "task " + nameOf(p.entryPoint_->task) + " succeeded in " + nameOf(p.state_) +
          (p.status_ == PlanStatus::Success ? "; plan succeeded" : ""));
  return true;
}

bool RuleBook::transitions(RunningPlan& p, bool synchronised) {
  if (p.state_ == nullptr || p.failHandlingNeeded_ || p.status_ == PlanStatus::Failed ||
      p.allocationNeeded_) {
    return false;
  }
  for (const auto* t : p.state_->outTransitions) {
    if ((t->synchronisation != nullptr) != synchronised) {
      continue;
    }
    const bool conditionHolds = holds(t->condition, p, &t->keyMapping);
    if (synchronised) {
      auto& sync = *engine_.seams_.syncModule;
      const auto decision = sync.ready(*t->synchronisation, *t, conditionHolds,
                                       syncInvolved(*t->synchronisation), now_);
      if (decision == SyncDecision::TimedOut) {
        fail(p);
        log(Rule::STrans, p,
            "synchronisation " + nameOf(t->synchronisation) +
                " timed out; the plan fails (fail count " + std::to_string(p.failCount_) + ")");
        return true;
      }
      if (decision != SyncDecision::Pass) {
        continue;
      }
      sync.passed(*t->synchronisation, now_);
    } else if (!conditionHolds) {
      continue;
    }
    const auto* from = p.state_;
    // The optimistic assumption: teammates in this state take the transition too.
    std::set<AgentId> followers;
    if (observer_) {
      for (const auto a : observer_->inState(from->id)) {
        followers.insert(a);
      }
      for (const auto a : p.expected_) {
        followers.insert(a);
      }
    }
    enterState(p, t->to);
    p.expected_ = std::move(followers);
    for (const auto* c : {t->preCondition, t->condition}) {
      if (c != nullptr &&
          std::find(p.activated_.begin(), p.activated_.end(), c) == p.activated_.end()) {
        p.activated_.push_back(c);
      }
    }
    log(synchronised ? Rule::STrans : Rule::Trans, p,
        nameOf(from) + " -> " + nameOf(t->to) + " (transition " + nameOf(t) + ")");
    return true;
  }
  return false;
}

bool RuleBook::alloc(RunningPlan& p) {
  if (!p.allocationNeeded_ || p.failHandlingNeeded_) {
    return false;
  }
  if (p.entryPoint_ == nullptr) {
    // The root: which task of the master plan does the agent take?
    p.allocationNeeded_ = false;
    const auto allocation = allocate(nullptr, {master_}, nullptr);
    if (!allocation) {
      p.expansionFailed_ = true;
      log(Rule::Alloc, p, "no task of " + nameOf(master_) + " is valid for this agent");
      return true;
    }
    p.teamEpoch_ = teamEpoch_;
    if (allocation->entryPoint == nullptr) {
      p.idle_ = true;
      p.utility_ = allocation->utility;
      log(Rule::Alloc, p, "idle: every task of " + nameOf(master_) + " is full");
      return true;
    }
    p.idle_ = false;
    p.entryPoint_ = allocation->entryPoint;
    for (const auto a : allocation->agentsOn(allocation->entryPoint)) {
      if (a != engine_.options_.agent) {
        p.expected_.insert(a);  // the optimistic assumption: they start here too
      }
    }
    p.utility_ = allocation->utility;
    enterState(p, allocation->entryPoint->state);
    log(Rule::Alloc, p, "task " + nameOf(p.entryPoint_->task) + ", state " + nameOf(p.state_));
    return true;
  }
  p.allocationNeeded_ = false;
  deactivateChildren(p);
  std::string detail;
  for (const auto& use : p.state_->uses) {
    std::string problem;
    auto child = makeChild(p, use, problem);
    if (!child) {
      p.children_.clear();
      p.expansionFailed_ = true;
      log(Rule::Alloc, p, "state " + nameOf(p.state_) + ": " + problem);
      return true;
    }
    detail += (detail.empty() ? "" : ", ") + child->abstractPlan().name +
              (child->entryPoint_ ? "[" + nameOf(child->entryPoint_->task) + "]" : "");
    p.children_.push_back(std::move(child));
  }
  log(Rule::Alloc, p, "state " + nameOf(p.state_) + ": " + (detail.empty() ? "-" : detail));
  return true;
}

// Adapt (thesis §3.4.2): re-evaluates the allocation of the plan's own task (for the master
// plan) and of its sub-plans: every adaptPeriod, when the team changed, when an authority
// decided, and at once when the observed allocation has become invalid (a teammate left, two
// took the same task). The agent switches when the allocation it holds is invalid or another is
// better by more than the plan's utility threshold.
bool RuleBook::adapt(RunningPlan& p) {
  if (p.failHandlingNeeded_ || (p.state_ == nullptr && !p.idle_)) {
    return false;
  }
  const auto period = engine_.options_.adaptPeriod;
  const bool periodic = period > Duration::zero() && now_ - p.lastAdapt_ >= period;
  if (periodic) {
    p.lastAdapt_ = now_;
  }
  const bool team = observer_ != nullptr;
  if (p.parent_ == nullptr && p.entryPoint_ != nullptr && team &&
      reconsider(p, nullptr, periodic || p.teamEpoch_ != teamEpoch_)) {
    return true;
  }
  if (!periodic && !team) {
    return false;
  }
  for (auto& slot : p.children_) {
    RunningPlan& c = *slot;
    if (c.isBehaviour() || c.use_ == nullptr || c.status_ == PlanStatus::Failed ||
        c.failHandlingNeeded_ || c.retired_) {
      continue;
    }
    if (reconsider(c, &p, periodic || c.teamEpoch_ != teamEpoch_)) {
      return true;
    }
  }
  return false;
}

// ---------------------------------------------------------------------------------------------
// Repair rules of plans

bool RuleBook::pTopFail(RunningPlan& p) {
  if (p.parent_ != nullptr || !p.failHandlingNeeded_) {
    return false;
  }
  log(Rule::PTopFail, p,
      "master plan failed (fail count " + std::to_string(p.failCount_) + "); starting over");
  reinit_ = true;
  return true;
}

// PRedo (thesis §3.4.2) restarts the agent's task of a plan whose failure it can repair in place:
// either the agent reached a failure state of the plan while everything else still holds (the
// thesis's case: it comes before PAbort, so the plan is not aborted at all), or a failure came up
// from a child (BProp, PProp, NExpand: PAbort does not apply to those, as in the ALICA engine).
// Both only while the fail count is within EngineOptions::planRedoRetries.
bool RuleBook::pRedo(RunningPlan& p) {
  if (p.entryPoint_ == nullptr || p.state_ == nullptr || p.retired_) {
    return false;
  }
  const int retries = engine_.options_.planRedoRetries;
  const bool reachedFailureState =
      !p.failHandlingNeeded_ && p.state_->kind == model::StateKind::Failure;
  std::string cause;
  if (reachedFailureState && p.failCount_ < retries) {
    cause = "reached failure state " + nameOf(p.state_);
  } else if (p.failHandlingNeeded_ && p.parent_ != nullptr && p.failCount_ <= retries) {
    cause = "failure from below";
  } else {
    return false;
  }
  if (!holds(p.plan_->runtimeCondition, p)) {
    return false;  // PAbort's case
  }
  if (reachedFailureState) {
    ++p.failCount_;
  }
  p.failHandlingNeeded_ = false;
  p.status_ = PlanStatus::Running;
  p.succeeded_.erase(p.entryPoint_);
  enterState(p, p.entryPoint_->state);
  log(Rule::PRedo, p,
      cause + ": restart task " + nameOf(p.entryPoint_->task) + " in " + nameOf(p.state_) +
          " (fail count " + std::to_string(p.failCount_) + ")");
  return true;
}

bool RuleBook::pAbort(RunningPlan& p) {
  if (p.failHandlingNeeded_ || p.state_ == nullptr) {
    return false;
  }
  std::string reason;
  if (p.state_->kind == model::StateKind::Failure) {
    reason = "reached failure state " + nameOf(p.state_);
  } else if (!holds(p.plan_->runtimeCondition, p)) {
    reason = "runtime condition " + nameOf(p.plan_->runtimeCondition) + " does not hold";
  } else {
    return false;
  }
  fail(p);
  log(Rule::PAbort, p, reason + " (fail count " + std::to_string(p.failCount_) + ")");
  return true;
}

bool RuleBook::pReplace(RunningPlan& p) {
  const auto& o = engine_.options_;
  if (p.parent_ == nullptr || !p.failHandlingNeeded_ ||
      p.failCount_ > o.planRedoRetries + o.planReplaceRetries) {
    return false;
  }
  auto& parent = *p.parent_;
  parent.failedChildren_[p.plan_->id] = p.failCount_;
  parent.allocationNeeded_ = true;
  p.failHandlingNeeded_ = false;
  p.retired_ = true;
  log(Rule::PReplace, p,
      "new allocation in state " + nameOf(parent.state_) + " of " + nameOf(parent.plan_) +
          " (fail count " + std::to_string(p.failCount_) + ")");
  return true;
}

bool RuleBook::pProp(RunningPlan& p) {
  if (p.parent_ == nullptr || !p.failHandlingNeeded_) {
    return false;
  }
  p.failHandlingNeeded_ = false;
  p.retired_ = true;
  fail(*p.parent_);
  log(Rule::PProp, p,
      "failure goes up to " + nameOf(p.parent_->plan_) + " (its fail count " +
          std::to_string(p.parent_->failCount_) + ")");
  return true;
}

bool RuleBook::nExpand(RunningPlan& p) {
  if (!p.expansionFailed_) {
    return false;
  }
  p.expansionFailed_ = false;
  fail(p);
  log(Rule::NExpand, p, "no valid allocation (fail count " + std::to_string(p.failCount_) + ")");
  return true;
}

// ---------------------------------------------------------------------------------------------
// Rules of behaviours

bool RuleBook::bSuccess(RunningPlan& b) {
  if (b.status_ != PlanStatus::Success || !b.run_ || !b.run_->active()) {
    return false;
  }
  stopBehaviour(b);
  std::string post = "";
  if (const auto* c = b.behaviour_->postCondition) {
    const auto it = conditions_.find(c);
    post = it == conditions_.end()
               ? "; postcondition " + nameOf(c) + " asserted"
               : "; postcondition " + nameOf(c) + (holds(c, b) ? " holds" : " does not hold");
  }
  b.postConditionAsserted_ = true;
  log(Rule::BSuccess, b, "behaviour " + b.behaviour_->name + " succeeded" + post);
  return true;
}

bool RuleBook::bStart(RunningPlan& b) {
  if (b.status_ != PlanStatus::Waiting) {
    return false;
  }
  if (!holds(b.behaviour_->preCondition, b)) {
    return false;  // waits; checked again every iteration
  }
  startBehaviour(b);
  log(Rule::Alloc, b, "start behaviour " + b.behaviour_->name);
  return true;
}

bool RuleBook::bAbort(RunningPlan& b) {
  if (!b.run_ || !b.run_->active()) {
    return false;
  }
  std::string reason;
  if (b.status_ == PlanStatus::Failed) {
    reason = "behaviour " + b.behaviour_->name + " failed";
    if (const std::string why = b.run_->context().failureReason(); !why.empty()) {
      reason += ": " + why;
    }
  } else if (b.status_ == PlanStatus::Running && !holds(b.behaviour_->runtimeCondition, b)) {
    reason = "runtime condition " + nameOf(b.behaviour_->runtimeCondition) + " of " +
             b.behaviour_->name + " does not hold";
  } else {
    return false;
  }
  stopBehaviour(b);
  b.status_ = PlanStatus::Failed;
  ++b.failCount_;
  b.failHandlingNeeded_ = true;
  log(Rule::BAbort, b, reason + " (fail count " + std::to_string(b.failCount_) + ")");
  return true;
}

bool RuleBook::bRedo(RunningPlan& b) {
  if (b.status_ != PlanStatus::Failed || !b.failHandlingNeeded_ ||
      b.failCount_ > engine_.options_.behaviourRetries) {
    return false;
  }
  b.failHandlingNeeded_ = false;
  b.status_ = PlanStatus::Waiting;
  if (!holds(b.behaviour_->preCondition, b)) {
    log(Rule::BRedo, b, "restart of " + b.behaviour_->name + " waits for its precondition");
    return true;
  }
  startBehaviour(b);
  log(Rule::BRedo, b,
      "restart behaviour " + b.behaviour_->name + " (fail count " + std::to_string(b.failCount_) +
          ")");
  return true;
}

bool RuleBook::bProp(RunningPlan& b) {
  if (b.status_ != PlanStatus::Failed || !b.failHandlingNeeded_ || b.parent_ == nullptr) {
    return false;
  }
  b.failHandlingNeeded_ = false;
  b.retired_ = true;
  fail(*b.parent_);
  log(Rule::BProp, b,
      "failure of " + b.behaviour_->name + " goes up to " + nameOf(b.parent_->plan_) +
          " (its fail count " + std::to_string(b.parent_->failCount_) + ")");
  return true;
}

// ---------------------------------------------------------------------------------------------
// Helpers

}  // namespace knowteam::engine
