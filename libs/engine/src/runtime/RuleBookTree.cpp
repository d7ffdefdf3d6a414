// The rule book's operations on the running-plan tree: entering states, failing, starting and
// stopping behaviours, choosing and creating children, evaluating conditions; and what it logs and
// shows of the tree (snapshots, the published plan tree).
#include <algorithm>

#include "BehaviourRun.hpp"
#include "RuleBook.hpp"

namespace knowteam::engine {

using model::AbstractPlanKind;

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
