#include "RuleBook.hpp"

#include <algorithm>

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
    throw MissingImplementationError(std::move(missing));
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

}  // namespace knowteam::engine
