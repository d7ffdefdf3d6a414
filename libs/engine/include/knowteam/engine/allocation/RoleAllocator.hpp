#pragma once

#include <map>
#include <string>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/engine/model/Model.hpp"

namespace knowteam::engine {

// An agent as role allocation sees it: its id and the capabilities it announced.
struct AgentProfile {
  AgentId id;
  std::map<std::string, std::string> capabilities;
};

// Role allocation (RoleAlloc, thesis §3.1.5): roles for the whole team, recomputed when agents
// join or leave or a capability changes. Every agent computes it from its own view.
class RoleAllocator {
 public:
  virtual ~RoleAllocator() = default;
  // A role (or null: none fits) for each agent of `team` (id order, self included).
  virtual std::map<AgentId, const model::Role*> allocate(const model::Model& model,
                                                         const std::vector<AgentProfile>& team) = 0;
  // True when the result is the team's (every agent computes the same); false when it is only
  // right for the local agent and teammates' roles come from their RoleSwitch messages.
  virtual bool decidesForTeam() const = 0;
};

// A fixed role by name (Alica.yaml's DefaultRole), else the first role of the default role set;
// each agent configures its own.
class StaticRoleAllocator final : public RoleAllocator {
 public:
  explicit StaticRoleAllocator(std::string roleName = {}) : roleName_(std::move(roleName)) {}
  // Throws InputError when the named role does not exist.
  std::map<AgentId, const model::Role*> allocate(const model::Model& model,
                                                 const std::vector<AgentProfile>& team) override;
  bool decidesForTeam() const override { return false; }
  const model::Role* role(const model::Model& model) const;

 private:
  std::string roleName_;
};

// Roles from capabilities: a role's characteristics are requirements, "key" (the agent has the
// capability) or "key=value" (with that value). Roles of the default role set are filled in model
// order, each first by the qualified agent with the lowest id; then every agent left gets the
// role it qualifies for that has the fewest agents (ties: model order). An agent that qualifies for
// no role gets none and takes no task. Deterministic, so agents with the same view agree.
class CapabilityRoleAllocator final : public RoleAllocator {
 public:
  std::map<AgentId, const model::Role*> allocate(const model::Model& model,
                                                 const std::vector<AgentProfile>& team) override;
  bool decidesForTeam() const override { return true; }
  static bool qualifies(const model::Role& role, const AgentProfile& agent);
};

}  // namespace knowteam::engine
