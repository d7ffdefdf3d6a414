#pragma once

#include <map>
#include <string>
#include <vector>

#include "knowteam/engine/model/Task.hpp"

namespace knowteam::engine::model {

struct RoleSet;

// How suitable a role is for each task (thesis §3.1.5). Tasks the role does not list get the role
// set's default priority. A negative priority means the role never takes the task.
struct Role : Element {
  std::map<const Task*, double> taskPriorities;
  std::vector<std::string> characteristics;
  const RoleSet* roleSet = nullptr;

  double priority(const Task* task) const;
  bool allows(const Task* task) const { return priority(task) >= 0.0; }
};

struct RoleSet : Element {
  double defaultPriority = 0.5;
  bool defaultRoleSet = false;
  std::vector<Role> roles;
};

}  // namespace knowteam::engine::model
