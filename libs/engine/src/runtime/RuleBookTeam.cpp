// The rule book's side of the team (thesis §3.4.1, §3.4.3): messages in, roles, who is in which
// context, allocation requests for the whole context, Adapt across the team, conflict handling
// by authority, and what the agent tells its teammates.
#include <algorithm>
#include <limits>

#include "../constraints/QueryService.hpp"
#include "BehaviourRun.hpp"
#include "RuleBook.hpp"

namespace knowteam::engine {

namespace {

// How deep Alloc looks below an entry point for a valid allocation before it commits to it.
constexpr int kMaxExpandDepth = 4;

std::string taskOf(const model::EntryPoint* ep) {
  return ep == nullptr ? std::string("(idle)") : nameOf(ep->task);
}

}  // namespace

void RuleBook::capabilitiesChanged() {
  teamChanged_ = true;
  announceNow_ = true;
}

std::vector<AgentId> RuleBook::teamAgents() const {
  return observer_ ? observer_->agents() : std::vector<AgentId>{engine_.options_.agent};
}

const model::Role* RuleBook::roleOf(AgentId agent) const {
  if (agent == engine_.options_.agent) {
    return role_;
  }
  if (!engine_.seams_.roleAllocator->decidesForTeam() && observer_) {
    // Each agent has its own fixed role: believe what the teammate says it is.
    if (const auto* t = observer_->find(agent); t != nullptr && t->roleId != 0) {
      for (const auto& set : engine_.model_.roleSets()) {
        for (const auto& r : set->roles) {
          if (r.id == t->roleId) {
            return &r;
          }
        }
      }
    }
  }
  const auto it = roles_.find(agent);
  return it == roles_.end() ? nullptr : it->second;
}

// ---------------------------------------------------------------------------------------------
// Messages

void RuleBook::handleMessages() {
  if (!observer_) {
    return;
  }
  std::vector<TeamMessage> inbox;
  {
    std::lock_guard lock(engine_.inboxMutex_);
    inbox.swap(engine_.inbox_);
  }
  auto* channel = engine_.seams_.teamChannel;
  bool changed = false;
  for (const auto& m : inbox) {
    const AgentId from = senderOf(m);
    if (observer_->fromStranger(m)) {
      auto& last = queried_[from];
      if (last == TimePoint{} || now_ - last >= engine_.options_.announcePeriod) {
        last = now_;
        channel->send(AgentQuery{engine_.options_.agent, planHash_});
      }
    }
    if (const auto* q = std::get_if<AgentQuery>(&m); q != nullptr && q->planHash == planHash_) {
      announceNow_ = true;
    }
    const auto* before = observer_->find(from);
    const model::ElementId roleBefore = before != nullptr ? before->roleId : 0;
    changed = observer_->receive(m, now_) || changed;
    if (const auto* after = observer_->find(from);
        after != nullptr && before != nullptr && after->roleId != roleBefore) {
      changed = true;  // a teammate's role changed
    }
    engine_.seams_.syncModule->receive(m, now_);
    if (const auto* a = std::get_if<AllocationAuthorityInfo>(&m)) {
      storeDecision(*a);
    }
    if (const auto* r = std::get_if<SolverResult>(&m); r != nullptr && observer_->find(from)) {
      engine_.queries_->results().storeShared(*r, now_);
    }
  }
  if (observer_->expire(now_)) {
    changed = true;
  }
  if (changed) {
    teamChanged_ = true;
  }
}

void RuleBook::announce() {
  auto* channel = engine_.seams_.teamChannel;
  if (channel == nullptr) {
    return;
  }
  const auto& o = engine_.options_;
  if (!announced_) {
    channel->send(AgentQuery{o.agent, planHash_});
  }
  if (announced_ && !announceNow_ && now_ - lastAnnounce_ < o.announcePeriod) {
    return;
  }
  announced_ = true;
  announceNow_ = false;
  lastAnnounce_ = now_;
  channel->send(
      AgentAnnouncement{o.agent, o.agentName, planHash_, role_ ? role_->id : 0, o.capabilities});
  // What monitors show: the deepest plan the agent works in.
  EngineInfo info{o.agent, nameOf(master_), {}, {}, role_ ? role_->name : "", {}, {}};
  const RunningPlan* n = root_.get();
  while (n != nullptr) {
    if (n->plan_ != nullptr) {
      info.currentPlan = n->plan_->name;
      info.currentState = n->state_ ? nameOf(n->state_) : "";
      info.currentTask = taskOf(n->entryPoint_);
    }
    const RunningPlan* next = nullptr;
    for (const auto& c : n->children_) {
      if (!c->isBehaviour() && !c->retired_) {
        next = c.get();
        break;
      }
    }
    n = next;
  }
  if (observer_ && root_ && root_->state_ != nullptr) {
    info.agentsWithMe = observer_->inState(root_->state_->id);
  }
  channel->send(info);
}

void RuleBook::storeDecision(const AllocationAuthorityInfo& info) {
  const AgentId self = engine_.options_.agent;
  if (info.authority != info.sender || !(info.authority < self)) {
    return;  // only an agent with more authority decides for this one
  }
  const model::ElementId key = info.planType != 0 ? info.planType : info.planId;
  decisions_[{info.parentState, key}] = {info, now_};
}

std::vector<AgentId> RuleBook::syncInvolved(const model::Synchronisation& sync) const {
  std::set<AgentId> ids{engine_.options_.agent};
  if (observer_) {
    for (const auto* t : sync.transitions) {
      if (t != nullptr && t->from != nullptr) {
        for (const auto a : observer_->inState(t->from->id)) {
          ids.insert(a);
        }
      }
    }
  }
  return {ids.begin(), ids.end()};
}

// ---------------------------------------------------------------------------------------------
// Allocation requests

std::vector<AgentId> RuleBook::contextAgents(const RunningPlan* parent) const {
  const AgentId self = engine_.options_.agent;
  if (!observer_) {
    return {self};
  }
  if (parent == nullptr) {
    return observer_->agents();
  }
  std::set<AgentId> ids{self};
  if (parent->state_ != nullptr) {
    for (const auto a : observer_->inState(parent->state_->id)) {
      ids.insert(a);
    }
    for (const auto a : parent->expected_) {
      const auto* t = observer_->find(a);
      if (t == nullptr) {
        continue;  // dropped meanwhile
      }
      const auto& states = t->tree.stateIds;
      if (t->hasTree && t->treeHeard > parent->stateEntered_ &&
          std::find(states.begin(), states.end(), parent->state_->id) == states.end()) {
        continue;  // it said it went elsewhere
      }
      ids.insert(a);
    }
  }
  return {ids.begin(), ids.end()};
}

std::vector<AgentInContext> RuleBook::describeAgents(
    const std::vector<AgentId>& ids, const std::vector<const model::Plan*>& candidates,
    const RunningPlan* current) const {
  const bool hasRoles = engine_.model_.defaultRoleSet() != nullptr;
  std::vector<AgentInContext> out;
  for (const auto id : ids) {
    AgentInContext a;
    a.id = id;
    a.role = roleOf(id);
    a.mayWork = !hasRoles || a.role != nullptr;
    if (!a.mayWork && id != engine_.options_.agent) {
      continue;  // a teammate without a role takes no task anywhere: not part of any allocation
    }
    if (id == engine_.options_.agent) {
      if (current != nullptr) {
        a.currentPlan = current->plan_;
        a.currentEntryPoint = current->idle_ ? nullptr : current->entryPoint_;
      }
    } else if (observer_) {
      for (const auto* plan : candidates) {
        if (const auto* ep = observer_->entryPointIn(id, *plan)) {
          a.currentPlan = plan;
          a.currentEntryPoint = ep;
          break;
        }
      }
    }
    out.push_back(a);
  }
  return out;
}

AllocationRequest RuleBook::makeRequest(const RunningPlan* parent,
                                        const std::vector<const model::Plan*>& candidates,
                                        const RunningPlan* current, int depth) {
  return makeRequestFor(contextAgents(parent), parent, candidates, current, depth);
}

AllocationRequest RuleBook::makeRequestFor(const std::vector<AgentId>& agents,
                                           const RunningPlan* parent,
                                           const std::vector<const model::Plan*>& candidates,
                                           const RunningPlan* current, int depth) {
  const auto& o = engine_.options_;
  AllocationRequest request;
  request.candidates = candidates;
  request.self = o.agent;
  request.agents = describeAgents(agents, candidates, current);
  if (parent != nullptr) {
    request.failures = parent->failedChildren_;
  }
  for (const auto* plan : candidates) {
    auto& done = request.succeeded[plan];
    if (current != nullptr && current->plan_ == plan) {
      done.assign(current->succeeded_.begin(), current->succeeded_.end());
    }
    if (observer_) {
      const auto team = observer_->succeededIn(*plan);
      done.insert(done.end(), team.begin(), team.end());
    }
  }
  const RunningPlan* context = parent != nullptr ? parent : root_.get();
  request.conditionsHold = [this, context](const model::Plan& plan) {
    return planConditionsHold(plan, *context);
  };
  request.domainUtility = [this](const model::Plan& plan, const model::EntryPoint& ep,
                                 const AgentInContext& agent) {
    const auto it = utilities_.find(&plan);
    return it == utilities_.end()
               ? 0.0
               : it->second->evaluate(UtilityContext{plan, ep, agent.role, engine_.world_});
  };
  request.priorityWeight = o.priorityWeight;
  request.similarityWeight = o.similarityWeight;
  request.expandable = [this, context, depth](const model::Plan& plan, const model::EntryPoint& ep,
                                              const std::vector<AgentId>& ids) {
    return canExpand(plan, ep, ids, context, depth + 1);
  };
  return request;
}

// Whether `agents` on `ep` find a valid allocation for every plan and plantype of its initial
// state, recursively (Alloc's look-ahead down the branch).
bool RuleBook::canExpand(const model::Plan& plan, const model::EntryPoint& ep,
                         const std::vector<AgentId>& agents, const RunningPlan* context,
                         int depth) {
  if (depth > kMaxExpandDepth || ep.state == nullptr) {
    return true;
  }
  for (const auto& use : ep.state->uses) {
    const auto* target = resolve(use.abstractPlan);
    if (target == nullptr) {
      return false;
    }
    if (target->kind == model::AbstractPlanKind::Behaviour) {
      continue;
    }
    auto candidates = candidatesFor(*context, target);
    std::erase(candidates, &plan);
    auto request = makeRequestFor(agents, context, candidates, nullptr, depth);
    request.failures.clear();
    if (!engine_.seams_.taskAllocator->allocate(request)) {
      return false;
    }
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Adapt across the team and conflicts

bool RuleBook::reconsider(RunningPlan& node, RunningPlan* parent, bool forced) {
  const AgentId self = engine_.options_.agent;
  std::vector<const model::Plan*> candidates;
  if (parent == nullptr) {
    candidates = {master_};
  } else {
    candidates = candidatesFor(*parent, resolve(node.use_->abstractPlan));
  }
  if (candidates.empty() || node.plan_ == nullptr) {
    return false;
  }
  const model::EntryPoint* mine = node.idle_ ? nullptr : node.entryPoint_;

  // An authority's fresh decision rules this node while it lasts.
  const model::ElementId parentState =
      parent != nullptr && parent->state_ != nullptr ? parent->state_->id : 0;
  const model::ElementId key = node.planType_ != nullptr ? node.planType_->id : node.plan_->id;
  if (const auto it = decisions_.find({parentState, key}); it != decisions_.end()) {
    if (now_ - it->second.heard > engine_.options_.authorityHold) {
      decisions_.erase(it);
    } else {
      const auto& d = it->second.info;
      const auto* plan = engine_.model_.plan(d.planId);
      bool listed = false;
      const model::EntryPoint* ep = nullptr;
      for (const auto& e : d.entryPointAgents) {
        if (std::find(e.agents.begin(), e.agents.end(), self) != e.agents.end()) {
          listed = true;
          ep = plan != nullptr ? plan->findEntryPoint(e.entryPoint) : nullptr;
        }
      }
      if (plan != nullptr && listed &&
          std::find(candidates.begin(), candidates.end(), plan) != candidates.end()) {
        if (plan != node.plan_ || ep != mine) {
          switchTo(node, parent, *plan, ep,
                   "authority " + d.authority.toString() + " decides: task " + taskOf(ep));
          return true;
        }
        return false;
      }
    }
  }

  // Nothing new about the team since the last check: the allocation is as valid as it was.
  const std::uint64_t version = observer_ ? observer_->version() : 0;
  if (!forced && !node.disagreeing_ && node.observed_ == version) {
    return false;
  }
  node.observed_ = version;
  const auto request = makeRequest(parent, candidates, &node);
  std::vector<const model::EntryPoint*> observed;
  for (const auto& a : request.agents) {
    observed.push_back(
        a.id == self ? mine : (a.currentPlan == node.plan_ ? a.currentEntryPoint : nullptr));
  }
  const bool valid = isValidAssignment(request, *node.plan_, observed);
  if (!forced && valid && !node.disagreeing_) {
    return false;
  }
  node.teamEpoch_ = teamEpoch_;
  const auto best = engine_.seams_.taskAllocator->allocate(request);
  if (!best) {
    return false;  // nothing valid now; the plan's own conditions decide what happens
  }
  detectConflict(node, parent, request, *best, observed);
  if (best->plan == node.plan_ && best->entryPoint == mine) {
    return false;
  }
  const double current = valid ? assignmentUtility(request, *node.plan_, observed)
                               : -std::numeric_limits<double>::infinity();
  if (valid && best->utility <= current + node.plan_->utilityThreshold) {
    return false;
  }
  switchTo(node, parent, *best->plan, best->entryPoint,
           valid ? "better allocation (utility " + std::to_string(best->utility) + " > " +
                       std::to_string(current) + ")"
                 : "the allocation observed is no longer valid");
  return true;
}

void RuleBook::switchTo(RunningPlan& node, RunningPlan* parent, const model::Plan& plan,
                        const model::EntryPoint* ep, const std::string& why) {
  const std::string from =
      nameOf(node.plan_) + "[" + taskOf(node.idle_ ? nullptr : node.entryPoint_) + "]";
  const std::string to = nameOf(&plan) + "[" + taskOf(ep) + "]";
  if (parent == nullptr) {
    // The master plan: the agent takes another of its tasks.
    deactivateChildren(node);
    node.succeeded_.clear();
    node.teamEpoch_ = teamEpoch_;
    node.disagreeing_ = false;
    node.idle_ = ep == nullptr;
    node.entryPoint_ = ep;
    if (ep != nullptr) {
      enterState(node, ep->state);
    } else {
      node.state_ = nullptr;
      node.allocationNeeded_ = false;
    }
    log(Rule::Adapt, node, from + " -> " + to + ": " + why);
    return;
  }
  Allocation forced;
  forced.plan = &plan;
  forced.entryPoint = ep;
  std::string problem;
  auto replacement = makeChild(*parent, *node.use_, problem, &forced);
  if (!replacement) {
    return;
  }
  for (auto& slot : parent->children_) {
    if (slot.get() == &node) {
      deactivateChildren(node);
      stopBehaviour(node);
      slot = std::move(replacement);
      log(Rule::Adapt, *parent, from + " -> " + to + ": " + why);
      return;
    }
  }
}

void RuleBook::detectConflict(RunningPlan& node, const RunningPlan* parent,
                              const AllocationRequest& request, const Allocation& mine,
                              const std::vector<const model::EntryPoint*>& observed) {
  bool agree = mine.plan == node.plan_ && mine.assignment.size() == observed.size();
  for (std::size_t i = 0; agree && i < observed.size(); ++i) {
    agree = mine.assignment[i].second == observed[i];
  }
  if (agree) {
    node.disagreeing_ = false;
    return;
  }
  const auto& o = engine_.options_;
  if (!node.disagreeing_) {
    node.disagreeing_ = true;
    node.disagreeSince_ = now_;
    // An allocation that keeps flipping (three disagreements within three conflict timeouts)
    // is a conflict as much as one that stays wrong.
    auto& recent = node.disagreements_;
    recent.push_back(now_);
    std::erase_if(recent, [&](TimePoint t) { return now_ - t > 3 * o.conflictTimeout; });
    if (recent.size() < 3) {
      return;
    }
    node.disagreeSince_ = now_ - o.conflictTimeout;
  }
  if (engine_.seams_.teamChannel == nullptr || now_ - node.disagreeSince_ < o.conflictTimeout ||
      request.agents.empty() || request.agents.front().id != o.agent ||
      now_ - node.authoritySent_ < o.conflictTimeout) {
    return;
  }
  // The lowest id in the context has the authority (thesis §3.4.3).
  node.authoritySent_ = now_;
  AllocationAuthorityInfo info;
  info.sender = o.agent;
  info.authority = o.agent;
  info.planId = mine.plan->id;
  info.parentState = parent != nullptr && parent->state_ != nullptr ? parent->state_->id : 0;
  info.planType = node.planType_ != nullptr ? node.planType_->id : 0;
  for (const auto& ep : mine.plan->entryPoints) {
    EntryPointAgents e{ep.id, mine.agentsOn(&ep)};
    if (!e.agents.empty()) {
      info.entryPointAgents.push_back(std::move(e));
    }
  }
  EntryPointAgents idle{0, mine.agentsOn(nullptr)};
  if (!idle.agents.empty()) {
    info.entryPointAgents.push_back(std::move(idle));
  }
  engine_.seams_.teamChannel->send(info);
  log(Rule::Adapt, node,
      "conflict: the team's allocation of " + nameOf(mine.plan) + " disagrees with ours for " +
          std::to_string(
              std::chrono::duration_cast<std::chrono::milliseconds>(now_ - node.disagreeSince_)
                  .count()) +
          " ms; deciding as authority");
}

}  // namespace knowteam::engine
