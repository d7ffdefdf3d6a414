#include "knowteam/core/Error.hpp"
#include "knowteam/engine/allocation/RoleAllocator.hpp"

namespace knowteam::engine {

const model::Role* StaticRoleAllocator::allocate(const model::Model& model, AgentId) {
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

}  // namespace knowteam::engine
