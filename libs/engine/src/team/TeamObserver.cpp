#include "knowteam/engine/team/TeamObserver.hpp"

#include <algorithm>

namespace knowteam::engine {

AgentId senderOf(const TeamMessage& message) {
  return std::visit([](const auto& m) { return m.sender; }, message);
}

const char* typeName(const TeamMessage& message) {
  static const char* const kNames[] = {"PlanTreeInfo", "AllocationAuthorityInfo",
                                       "SyncTalk",     "SyncReady",
                                       "RoleSwitch",   "EngineInfo",
                                       "AgentQuery",   "AgentAnnouncement",
                                       "SolverResult"};
  return kNames[message.index()];
}

TeamObserver::TeamObserver(AgentId self, std::uint64_t planHash, Duration timeout, Logger logger)
    : self_(self), planHash_(planHash), timeout_(timeout), logger_(std::move(logger)) {}

bool TeamObserver::fromStranger(const TeamMessage& message) const {
  const AgentId from = senderOf(message);
  return from != self_ && teammates_.count(from) == 0 && incompatible_.count(from) == 0 &&
         !std::holds_alternative<AgentAnnouncement>(message);
}

bool TeamObserver::receive(const TeamMessage& message, TimePoint now) {
  const AgentId from = senderOf(message);
  if (from == self_) {
    return false;
  }
  if (const auto* a = std::get_if<AgentAnnouncement>(&message)) {
    if (a->planHash != planHash_) {
      if (incompatible_.insert(from).second) {
        logger_.warn(
            "ignoring agent {} ('{}'): it runs another plan set (plan hash {:x}, ours {:x})",
            from.toString(), a->name, a->planHash, planHash_);
      }
      return false;
    }
    incompatible_.erase(from);
    auto [it, joined] = teammates_.try_emplace(from);
    Teammate& t = it->second;
    const bool changed = joined || t.capabilities != a->capabilities;
    t.id = from;
    t.name = a->name;
    t.capabilities = a->capabilities;
    if (a->roleId != 0) {
      t.roleId = a->roleId;
    }
    t.lastHeard = std::max(t.lastHeard, now);
    if (changed) {
      ++version_;
    }
    if (joined) {
      logger_.info("agent {} ('{}') joined the team", from.toString(), a->name);
    }
    return changed;
  }
  const auto it = teammates_.find(from);
  if (it == teammates_.end()) {
    return false;  // a stranger: heard of only once it announces itself
  }
  Teammate& t = it->second;
  t.lastHeard = std::max(t.lastHeard, now);
  if (const auto* tree = std::get_if<PlanTreeInfo>(&message)) {
    if (!t.hasTree || t.tree.stateIds != tree->stateIds ||
        t.tree.entryPointIds != tree->entryPointIds ||
        t.tree.succeededEntryPoints != tree->succeededEntryPoints) {
      ++version_;
    }
    t.tree = *tree;
    t.hasTree = true;
    t.treeHeard = now;
  } else if (const auto* role = std::get_if<RoleSwitch>(&message)) {
    version_ += t.roleId != role->roleId ? 1 : 0;
    t.roleId = role->roleId;
  }
  return false;
}

bool TeamObserver::expire(TimePoint now) {
  bool dropped = false;
  for (auto it = teammates_.begin(); it != teammates_.end();) {
    if (now - it->second.lastHeard > timeout_) {
      logger_.info("agent {} ('{}') is silent for longer than {} ms: dropped from the team",
                   it->first.toString(), it->second.name,
                   std::chrono::duration_cast<std::chrono::milliseconds>(timeout_).count());
      it = teammates_.erase(it);
      dropped = true;
      ++version_;
    } else {
      ++it;
    }
  }
  return dropped;
}

std::vector<AgentId> TeamObserver::agents() const {
  std::vector<AgentId> out{self_};
  for (const auto& [id, t] : teammates_) {
    out.push_back(id);
  }
  std::sort(out.begin(), out.end());
  return out;
}

const Teammate* TeamObserver::find(AgentId id) const {
  const auto it = teammates_.find(id);
  return it == teammates_.end() ? nullptr : &it->second;
}

std::vector<AgentId> TeamObserver::inState(model::ElementId stateId) const {
  std::vector<AgentId> out;
  for (const auto& [id, t] : teammates_) {
    if (t.hasTree && std::find(t.tree.stateIds.begin(), t.tree.stateIds.end(), stateId) !=
                         t.tree.stateIds.end()) {
      out.push_back(id);
    }
  }
  return out;
}

const model::EntryPoint* TeamObserver::entryPointIn(AgentId id, const model::Plan& plan) const {
  const auto* t = find(id);
  if (t == nullptr || !t->hasTree) {
    return nullptr;
  }
  const auto& ep = t->tree.entryPointIds;
  for (std::size_t i = 0; i < t->tree.stateIds.size() && i < ep.size(); ++i) {
    if (plan.findState(t->tree.stateIds[i]) != nullptr) {
      return plan.findEntryPoint(ep[i]);
    }
  }
  return nullptr;
}

std::vector<const model::EntryPoint*> TeamObserver::succeededIn(const model::Plan& plan) const {
  std::vector<const model::EntryPoint*> out;
  for (const auto& [id, t] : teammates_) {
    if (!t.hasTree) {
      continue;
    }
    for (const auto epId : t.tree.succeededEntryPoints) {
      if (const auto* ep = plan.findEntryPoint(epId)) {
        out.push_back(ep);
      }
    }
  }
  return out;
}

}  // namespace knowteam::engine
