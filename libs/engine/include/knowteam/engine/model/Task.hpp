#pragma once

#include <vector>

#include "knowteam/engine/model/ElementId.hpp"

namespace knowteam::engine::model {

struct TaskRepository;

// The abstract purpose of one state machine of a plan (thesis §3.1.1).
struct Task : Element {
  const TaskRepository* repository = nullptr;
};

struct TaskRepository : Element {
  std::vector<Task> tasks;
};

}  // namespace knowteam::engine::model
