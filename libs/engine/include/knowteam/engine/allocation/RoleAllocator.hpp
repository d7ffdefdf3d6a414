#pragma once

#include <string>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/engine/model/Model.hpp"

namespace knowteam::engine {

// Role allocation seam (RoleAlloc): the team issue assigns roles to the whole team from
// capabilities when agents join or leave.
class RoleAllocator {
 public:
  virtual ~RoleAllocator() = default;
  // The local agent's role; null when the model has no role set.
  virtual const model::Role* allocate(const model::Model& model, AgentId self) = 0;
};

// A fixed role by name (Alica.yaml's DefaultRole), else the first role of the default role set.
class StaticRoleAllocator final : public RoleAllocator {
 public:
  explicit StaticRoleAllocator(std::string roleName = {}) : roleName_(std::move(roleName)) {}
  // Throws InputError when the named role does not exist.
  const model::Role* allocate(const model::Model& model, AgentId self) override;

 private:
  std::string roleName_;
};

}  // namespace knowteam::engine
