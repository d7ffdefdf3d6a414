#include <algorithm>

#include "knowteam/engine/allocation/RoleAllocator.hpp"

namespace knowteam::engine {

bool CapabilityRoleAllocator::qualifies(const model::Role& role, const AgentProfile& agent) {
  for (const auto& c : role.characteristics) {
    const auto eq = c.find('=');
    const std::string key = eq == std::string::npos ? c : c.substr(0, eq);
    const auto it = agent.capabilities.find(key);
    if (it == agent.capabilities.end()) {
      return false;
    }
    if (eq != std::string::npos && it->second != c.substr(eq + 1)) {
      return false;
    }
  }
  return true;
}

std::map<AgentId, const model::Role*> CapabilityRoleAllocator::allocate(
    const model::Model& model, const std::vector<AgentProfile>& team) {
  std::map<AgentId, const model::Role*> out;
  for (const auto& a : team) {
    out[a.id] = nullptr;
  }
  const auto* set = model.defaultRoleSet();
  if (set == nullptr || set->roles.empty()) {
    return out;
  }
  std::vector<const AgentProfile*> agents;
  for (const auto& a : team) {
    agents.push_back(&a);
  }
  std::sort(agents.begin(), agents.end(),
            [](const AgentProfile* a, const AgentProfile* b) { return a->id < b->id; });
  std::map<const model::Role*, int> filled;
  std::vector<bool> assigned(agents.size(), false);
  // Each role once, by the best-matching qualified agent.
  for (const auto& role : set->roles) {
    int best = -1;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      if (!assigned[i] && qualifies(role, *agents[i])) {
        best = static_cast<int>(i);
        break;  // every qualified agent matches all characteristics: lowest id wins
      }
    }
    if (best >= 0) {
      assigned[static_cast<std::size_t>(best)] = true;
      out[agents[static_cast<std::size_t>(best)]->id] = &role;
      ++filled[&role];
    }
  }
  // The rest: the qualified role with the fewest agents.
  for (std::size_t i = 0; i < agents.size(); ++i) {
    if (assigned[i]) {
      continue;
    }
    const model::Role* choice = nullptr;
    for (const auto& role : set->roles) {
      if (qualifies(role, *agents[i]) && (choice == nullptr || filled[&role] < filled[choice])) {
        choice = &role;
      }
    }
    if (choice != nullptr) {
      out[agents[i]->id] = choice;
      ++filled[choice];
    }
  }
  return out;
}

}  // namespace knowteam::engine
