#include "RuleBook.hpp"

#include <algorithm>
#include <set>

#include "BehaviourRun.hpp"
#include "knowteam/engine/team/PlanHash.hpp"

namespace knowteam::engine {

using model::AbstractPlanKind;

namespace {

std::vector<std::string> keysOf(const model::Element& e, const std::string& implementation = {}) {
  std::vector<std::string> keys;
  if (!implementation.empty()) {
    keys.push_back(implementation);
  }
  if (!e.name.empty()) {
    keys.push_back(e.name);
  }
  keys.push_back(std::to_string(e.id));
  return keys;
}

std::string describe(const char* kind, const model::Element& e) {
  return std::string(kind) + " '" + nameOf(&e) + "' (" + std::to_string(e.id) + ", " + e.file + ")";
}

}  // namespace

RuleBook::RuleBook(Engine& engine) : engine_(engine) {
  const auto& model = engine_.model_;
  const auto& name = engine_.options_.masterPlan;
  if (name.empty()) {
    const auto masters = model.masterPlans();
    if (masters.size() != 1) {
      throw InputError("no master plan given and the model has " + std::to_string(masters.size()) +
                       " plans marked masterPlan");
    }
    master_ = masters.front();
  } else {
    master_ = model.planByName(name);
    if (master_ == nullptr) {
      throw InputError("no plan named '" + name + "'");
    }
  }
  bind();
  if (engine_.seams_.teamChannel != nullptr) {
    planHash_ = planHash(model);
    observer_ = std::make_unique<TeamObserver>(engine_.options_.agent, planHash_,
                                               engine_.options_.agentTimeout, engine_.logger_);
  }
  if (engine_.options_.threading == BehaviourThreading::Pool) {
    pool_ = std::make_unique<BehaviourPool>(engine_.clock_, engine_.options_.poolThreads);
  }
}

RuleBook::~RuleBook() {
  if (root_) {
    deactivateChildren(*root_);
  }
}

const model::AbstractPlan* RuleBook::resolve(const model::AbstractPlan* ap) const {
  if (ap != nullptr && ap->kind == AbstractPlanKind::Placeholder) {
    const auto it = placeholders_.find(static_cast<const model::Placeholder*>(ap));
    return it == placeholders_.end() ? nullptr : it->second;
  }
  return ap;
}

void RuleBook::collect(const model::AbstractPlan* ap,
                       std::vector<const model::AbstractPlan*>& seen) {
  if (ap == nullptr || std::find(seen.begin(), seen.end(), ap) != seen.end()) {
    return;
  }
  seen.push_back(ap);
  if (ap->kind == AbstractPlanKind::Plan) {
    for (const auto& s : static_cast<const model::Plan*>(ap)->states) {
      for (const auto& u : s.uses) {
        collect(u.abstractPlan, seen);
      }
    }
  } else if (ap->kind == AbstractPlanKind::PlanType) {
    for (const auto& a : static_cast<const model::PlanType*>(ap)->plans) {
      collect(a.plan, seen);
    }
  } else if (ap->kind == AbstractPlanKind::Placeholder) {
    const auto& options = engine_.options_;
    const auto it = options.placeholders.find(ap->name);
    if (it != options.placeholders.end()) {
      const auto* target = engine_.model_.abstractPlanByName(it->second);
      if (target != nullptr && target->kind != AbstractPlanKind::Placeholder) {
        placeholders_[static_cast<const model::Placeholder*>(ap)] = target;
        collect(target, seen);
      }
    }
  }
}

void RuleBook::bind() {
  const auto& registry = engine_.registry_;
  const auto& options = engine_.options_;
  std::vector<std::string> missing;
  std::vector<const model::AbstractPlan*> reachable;
  collect(master_, reachable);

  const auto bindCondition = [&](const model::Condition* c, bool required) {
    if (c == nullptr || conditions_.count(c) > 0) {
      return;
    }
    const auto* factory = registry.findCondition(keysOf(*c));
    if (factory == nullptr && required && !options.defaultCondition.empty()) {
      factory = registry.findCondition({options.defaultCondition});
    }
    if (const auto* code = registry.findConstraint(keysOf(*c))) {
      if (auto constraint = (*code)()) {
        constraints_[c] = std::move(constraint);
      }
    }
    if (factory != nullptr) {
      conditions_[c] = (*factory)();
    } else if (required) {
      missing.push_back(describe(model::toString(c->role), *c) +
                        (c->conditionString.empty() ? "" : ": \"" + c->conditionString + "\""));
    }
  };

  for (const auto* ap : reachable) {
    switch (ap->kind) {
      case AbstractPlanKind::Plan: {
        const auto* plan = static_cast<const model::Plan*>(ap);
        bindCondition(plan->preCondition, true);
        bindCondition(plan->runtimeCondition, true);
        for (const auto& t : plan->transitions) {
          bindCondition(t.condition, true);
        }
        for (const auto& s : plan->states) {
          bindCondition(s.postCondition, false);
        }
        if (const auto* f = registry.findUtility(keysOf(*plan))) {
          utilities_[plan] = (*f)();
        } else if (options.requireUtilityFunctions) {
          missing.push_back(describe("utility function of plan", *plan));
        }
        break;
      }
      case AbstractPlanKind::Behaviour: {
        const auto* b = static_cast<const model::Behaviour*>(ap);
        const auto* factory = registry.findBehaviour(keysOf(*b, b->implementationName));
        if (factory == nullptr && !options.defaultBehaviour.empty()) {
          factory = registry.findBehaviour({options.defaultBehaviour});
        }
        if (factory != nullptr) {
          behaviours_[b] = *factory;
        } else {
          missing.push_back(describe("behaviour", *b));
        }
        bindCondition(b->preCondition, true);
        bindCondition(b->runtimeCondition, true);
        bindCondition(b->postCondition, false);
        break;
      }
      case AbstractPlanKind::Placeholder:
        if (placeholders_.count(static_cast<const model::Placeholder*>(ap)) == 0) {
          missing.push_back(describe("placeholder", *ap) +
                            " is bound to no plan or behaviour (EngineOptions::placeholders)");
        }
        break;
      case AbstractPlanKind::PlanType:
        break;
    }
  }
  if (!missing.empty()) {
    std::string text = std::to_string(missing.size()) + " element(s) without an implementation:";
    for (const auto& m : missing) {
      text += "\n  " + m;
    }
    throw MissingImplementationError(text);
  }
}

// ---------------------------------------------------------------------------------------------
// Iteration

void RuleBook::iterate() {
  ++iteration_;
  now_ = engine_.clock_.now();
  handleMessages();
  if (root_) {
    collectOutcomes(*root_);
  }
  if (!root_) {
    init();
  }
  if (teamChanged_) {
    roleAlloc();
  }
  visit(*root_);
  if (reinit_) {
    reinit_ = false;
    deactivateChildren(*root_);
    root_.reset();
    init();
  }
  engine_.seams_.syncModule->tick(now_);
  publishTree();
  announce();
  shareSolverResults();
}

void RuleBook::init() {
  root_ = std::make_unique<RunningPlan>(RunningPlan::Kind::Plan, nullptr);
  root_->plan_ = master_;
  root_->blackboard_ = std::make_shared<Blackboard>();
  root_->allocationNeeded_ = true;
  root_->stateEntered_ = now_;
  root_->lastAdapt_ = now_;
  log(Rule::Init, *root_, "agent starts in master plan " + nameOf(master_));
}

void RuleBook::roleAlloc() {
  teamChanged_ = false;
  ++teamEpoch_;
  std::vector<AgentProfile> team{{engine_.options_.agent, engine_.options_.capabilities}};
  if (observer_) {
    for (const auto& [id, t] : observer_->teammates()) {
      team.push_back({id, t.capabilities});
    }
  }
  std::sort(team.begin(), team.end(),
            [](const AgentProfile& a, const AgentProfile& b) { return a.id < b.id; });
  auto& allocator = *engine_.seams_.roleAllocator;
  roles_ = allocator.allocate(engine_.model_, team);
  const auto* previous = role_;
  role_ = roles_[engine_.options_.agent];
  std::string detail = "role " + (role_ ? role_->name : std::string("(none)"));
  if (team.size() > 1) {
    detail += " in a team of " + std::to_string(team.size());
  }
  log(Rule::RoleAlloc, *root_, detail);
  if (engine_.seams_.teamChannel != nullptr && (previous != role_ || iteration_ <= 1)) {
    engine_.seams_.teamChannel->send(RoleSwitch{engine_.options_.agent, role_ ? role_->id : 0});
  }
}

void RuleBook::collectOutcomes(RunningPlan& node) {
  if (node.isBehaviour()) {
    if (node.run_ && node.run_->active()) {
      node.run_->poll(now_);
      const int outcome = node.run_->outcome();
      if (outcome == 1 && node.status_ == PlanStatus::Running) {
        node.status_ = PlanStatus::Success;
      } else if (outcome == 2 && node.status_ == PlanStatus::Running) {
        node.status_ = PlanStatus::Failed;
      }
    }
    return;
  }
  for (auto& c : node.children_) {
    collectOutcomes(*c);
  }
}

void RuleBook::visit(RunningPlan& node) {
  const int limit = std::max(1, engine_.options_.maxRuleApplications);
  for (int n = 0; n < limit && !reinit_; ++n) {
    const bool applied = node.isBehaviour() ? applyBehaviourRule(node) : applyPlanRule(node);
    if (!applied) {
      break;
    }
  }
  if (reinit_) {
    return;
  }
  for (std::size_t i = 0; i < node.children_.size(); ++i) {
    visit(*node.children_[i]);
  }
}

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

void RuleBook::fail(RunningPlan& p) {
  ++p.failCount_;
  p.failHandlingNeeded_ = true;
  p.status_ = PlanStatus::Failed;
}

void RuleBook::enterState(RunningPlan& p, const model::State* state) {
  deactivateChildren(p);
  p.state_ = state;
  p.stateEntered_ = now_;
  p.failedChildren_.clear();
  p.allocationNeeded_ = true;
  updatePlanStatus(p);
}

// Figure 3.5: a plan succeeds when every entry point that is required to succeed has enough
// successes (its minimum cardinality, at least one). With none required it is always successful.
void RuleBook::updatePlanStatus(RunningPlan& p) {
  if (p.failHandlingNeeded_ || p.status_ == PlanStatus::Failed || p.plan_ == nullptr) {
    return;
  }
  bool success = true;
  const auto team =
      observer_ ? observer_->succeededIn(*p.plan_) : std::vector<const model::EntryPoint*>{};
  for (const auto& ep : p.plan_->entryPoints) {
    if (ep.successRequired) {
      const int successes = (p.succeeded_.count(&ep) > 0 ? 1 : 0) +
                            static_cast<int>(std::count(team.begin(), team.end(), &ep));
      success = success && successes >= std::max(1, ep.minCardinality);
    }
  }
  p.status_ = success ? PlanStatus::Success : PlanStatus::Running;
}

void RuleBook::deactivateChildren(RunningPlan& p) {
  for (auto& c : p.children_) {
    deactivateChildren(*c);
    stopBehaviour(*c);
  }
  p.children_.clear();
}

void RuleBook::startBehaviour(RunningPlan& b) {
  const auto& factory = behaviours_.at(b.behaviour_);
  auto context = std::make_unique<BehaviourContext>(*b.behaviour_, b.parameters_, b.blackboard_,
                                                    engine_.world_, engine_.clock_);
  context->queries_ = engine_.queries_.get();
  context->node_ = &b;
  b.run_ = std::make_unique<BehaviourRun>(factory(), std::move(context), engine_.options_.threading,
                                          pool_.get());
  b.run_->start();
  b.status_ = PlanStatus::Running;
  b.run_->poll(now_);  // inline mode: the first run happens in the iteration that starts it
}

void RuleBook::stopBehaviour(RunningPlan& b) {
  if (!b.isBehaviour() || !b.run_) {
    return;
  }
  b.run_->stop();
  // Outputs flow back to the parent's blackboard when the behaviour ends (2023 key mapping).
  if (b.use_ != nullptr && b.parent_ != nullptr && b.blackboard_ != b.parent_->blackboard_) {
    for (const auto& out : b.use_->keyMapping.outputs) {
      if (auto v = b.blackboard_->get(out.childKey)) {
        b.parent_->blackboard_->set(out.parentKey, *v);
      }
    }
  }
}

std::vector<const model::Plan*> RuleBook::candidatesFor(const RunningPlan& parent,
                                                        const model::AbstractPlan* target) const {
  std::vector<const model::Plan*> candidates;
  if (target == nullptr) {
    return candidates;
  }
  if (target->kind == AbstractPlanKind::Plan) {
    candidates.push_back(static_cast<const model::Plan*>(target));
  } else if (target->kind == AbstractPlanKind::PlanType) {
    for (const auto& a : static_cast<const model::PlanType*>(target)->plans) {
      if (a.activated && a.plan != nullptr) {
        candidates.push_back(a.plan);
      }
    }
  }
  // Never an alternative that already runs above: that would expand forever.
  std::erase_if(candidates, [&parent](const model::Plan* plan) {
    for (const RunningPlan* n = &parent; n != nullptr; n = n->parent_) {
      if (n->plan_ == plan) {
        return true;
      }
    }
    return false;
  });
  return candidates;
}

std::unique_ptr<RunningPlan> RuleBook::makeChild(RunningPlan& parent,
                                                 const model::AbstractPlanUse& use,
                                                 std::string& problem, const Allocation* forced) {
  const auto* target = resolve(use.abstractPlan);
  if (target == nullptr) {
    problem = "placeholder " + nameOf(use.abstractPlan) + " is not bound";
    return nullptr;
  }
  auto child = std::make_unique<RunningPlan>(target->kind == AbstractPlanKind::Behaviour
                                                 ? RunningPlan::Kind::Behaviour
                                                 : RunningPlan::Kind::Plan,
                                             &parent);
  child->use_ = &use;
  child->parameters_ = use.parameters;
  child->blackboard_ =
      target->inheritBlackboard ? parent.blackboard_ : std::make_shared<Blackboard>();
  for (const auto& in : use.keyMapping.inputs) {
    if (in.parentKey) {
      if (auto v = parent.blackboard_->get(*in.parentKey)) {
        child->blackboard_->set(in.childKey, *v);
      }
    } else {
      child->blackboard_->set(in.childKey, in.value);
    }
  }
  child->stateEntered_ = now_;
  child->lastAdapt_ = now_;
  if (target->kind == AbstractPlanKind::Behaviour) {
    child->behaviour_ = static_cast<const model::Behaviour*>(target);
    child->status_ = PlanStatus::Waiting;
    return child;
  }
  const auto candidates = candidatesFor(parent, target);
  const auto allocation = forced != nullptr ? std::optional<Allocation>(*forced)
                                            : allocate(&parent, candidates, nullptr);
  if (!allocation) {
    problem = "no valid allocation for " + std::string(model::toString(target->kind)) + " " +
              nameOf(target) + " (" + std::to_string(candidates.size()) + " candidate(s))";
    return nullptr;
  }
  child->plan_ = allocation->plan;
  if (target->kind == AbstractPlanKind::PlanType) {
    child->planType_ = static_cast<const model::PlanType*>(target);
  }
  child->entryPoint_ = allocation->entryPoint;
  child->utility_ = allocation->utility;
  child->teamEpoch_ = teamEpoch_;
  const auto failed = parent.failedChildren_.find(allocation->plan->id);
  child->failCount_ = failed == parent.failedChildren_.end() ? 0 : failed->second;
  child->status_ = PlanStatus::Running;
  if (allocation->entryPoint == nullptr) {
    child->idle_ = true;  // every task it may take is full
    return child;
  }
  child->state_ = allocation->entryPoint->state;
  child->allocationNeeded_ = true;
  // Teammates the allocation put on the same task are expected there from now on.
  for (const auto a : allocation->agentsOn(allocation->entryPoint)) {
    if (a != engine_.options_.agent) {
      child->expected_.insert(a);
    }
  }
  return child;
}

std::optional<Allocation> RuleBook::allocate(const RunningPlan* parent,
                                             const std::vector<const model::Plan*>& candidates,
                                             const RunningPlan* current) {
  return engine_.seams_.taskAllocator->allocate(makeRequest(parent, candidates, current));
}

bool RuleBook::planConditionsHold(const model::Plan& plan, const RunningPlan& context) {
  return holds(plan.preCondition, context) && holds(plan.runtimeCondition, context);
}

bool RuleBook::holds(const model::Condition* c, const RunningPlan& node,
                     const model::KeyMapping* mapping) {
  if (c == nullptr) {
    return true;
  }
  const auto it = conditions_.find(c);
  if (it == conditions_.end()) {
    return false;  // cannot happen for bound conditions; unbound optional ones never hold
  }
  std::map<std::string, nlohmann::json> inputs;
  if (mapping != nullptr) {
    for (const auto& in : mapping->inputs) {
      if (in.parentKey) {
        if (auto v = node.blackboard_->get(*in.parentKey)) {
          inputs[in.childKey] = *v;
        }
      } else {
        inputs[in.childKey] = in.value;
      }
    }
  }
  return it->second->evaluate(ConditionContext{*c, node, inputs, engine_.world_, now_});
}

void RuleBook::log(Rule rule, const RunningPlan& node, std::string detail) {
  RuleApplication a;
  a.iteration = iteration_;
  a.time = now_;
  a.rule = rule;
  a.node = node.path();
  a.element = node.abstractPlan().id;
  a.detail = std::move(detail);
  engine_.logger_.debug("{}", a.toString());
  engine_.log_.add(std::move(a));
}

// ---------------------------------------------------------------------------------------------
// Observation

void RuleBook::snapshotNode(const RunningPlan& node, NodeSnapshot& out) const {
  out.behaviour = node.isBehaviour();
  out.id = node.abstractPlan().id;
  out.name = node.abstractPlan().name;
  if (node.planType_ != nullptr) {
    out.planTypeId = node.planType_->id;
    out.planTypeName = node.planType_->name;
  }
  if (node.entryPoint_ != nullptr) {
    out.entryPointId = node.entryPoint_->id;
    out.task = nameOf(node.entryPoint_->task);
  } else if (node.idle_) {
    out.task = "(idle)";
  }
  if (node.state_ != nullptr) {
    out.stateId = node.state_->id;
    out.stateName = node.state_->name;
    out.stateKind = model::toString(node.state_->kind);
  }
  out.status = node.status_;
  out.failCount = node.failCount_;
  out.utility = node.utility_;
  for (const auto& [k, v] : node.parameters_) {
    out.parameters[k] = v;
  }
  for (const auto& c : node.children_) {
    snapshotNode(*c, out.children.emplace_back());
  }
}

Snapshot RuleBook::snapshot() const {
  Snapshot s;
  s.agent = engine_.options_.agent;
  s.role = role_ != nullptr ? role_->name : "";
  s.iteration = iteration_;
  s.time = now_;
  if (root_) {
    snapshotNode(*root_, s.root.emplace());
  }
  return s;
}

// PlanTreeInfo: when the tree changed, at most once per planTreeMinInterval; and at least once
// per planTreeMaxInterval, so teammates know the agent is alive and where.
void RuleBook::publishTree() {
  auto* channel = engine_.seams_.teamChannel;
  if (channel == nullptr || !root_) {
    return;
  }
  PlanTreeInfo info{engine_.options_.agent, {}, {}, {}};
  std::vector<const RunningPlan*> todo{root_.get()};
  while (!todo.empty()) {
    const auto* n = todo.back();
    todo.pop_back();
    if (!n->isBehaviour() && n->state_ != nullptr && n->entryPoint_ != nullptr && !n->retired_) {
      info.stateIds.push_back(n->state_->id);
      info.entryPointIds.push_back(n->entryPoint_->id);
    }
    for (const auto* ep : n->succeeded_) {
      info.succeededEntryPoints.push_back(ep->id);
    }
    for (auto it = n->children_.rbegin(); it != n->children_.rend(); ++it) {
      todo.push_back(it->get());
    }
  }
  const bool changed = !treeSent_ || info.stateIds != lastTree_.stateIds ||
                       info.entryPointIds != lastTree_.entryPointIds ||
                       info.succeededEntryPoints != lastTree_.succeededEntryPoints;
  const auto since = now_ - lastTreeSent_;
  const auto& o = engine_.options_;
  if ((changed && (!treeSent_ || since >= o.planTreeMinInterval)) ||
      since >= o.planTreeMaxInterval) {
    channel->send(info);
    lastTree_ = std::move(info);
    lastTreeSent_ = now_;
    treeSent_ = true;
  }
}

}  // namespace knowteam::engine
