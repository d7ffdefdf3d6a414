#include "knowteam/core/Error.hpp"
#include "knowteam/engine/allocation/RoleAllocator.hpp"

namespace knowteam::engine {

const model::Role* StaticRoleAllocator::role(const model::Model& model) const {
  if (!roleName_.empty()) {
    std::string known;
    for (const auto& set : model.roleSets()) {
      for (const auto& role : set->roles) {
        if (role.name == roleName_) {
          return &role;
        }
        known += (known.empty() ? "" : ", ") + role.name;
      }
    }
    throw InputError(
        "no role named '" + roleName_ + "'" +
        (known.empty() ? std::string(" (the plans have no role set)") : "; roles: " + known));
  }
  const auto* set = model.defaultRoleSet();
  return (set == nullptr || set->roles.empty()) ? nullptr : &set->roles.front();
}

std::map<AgentId, const model::Role*> StaticRoleAllocator::allocate(
    const model::Model& model, const std::vector<AgentProfile>& team) {
  const auto* r = role(model);
  std::map<AgentId, const model::Role*> out;
  for (const auto& a : team) {
    out[a.id] = r;
  }
  return out;
}

}  // namespace knowteam::engine
