#include "knowteam/engine/runtime/RunningPlan.hpp"

#include "BehaviourRun.hpp"

namespace knowteam::engine {

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Waiting:
      return "waiting";
    case PlanStatus::Running:
      return "running";
    case PlanStatus::Success:
      return "success";
    case PlanStatus::Failed:
      return "failed";
  }
  return "?";
}

RunningPlan::RunningPlan(Kind kind, RunningPlan* parent) : kind_(kind), parent_(parent) {}

RunningPlan::~RunningPlan() = default;

const model::AbstractPlan& RunningPlan::abstractPlan() const {
  if (behaviour_ != nullptr) {
    return *behaviour_;
  }
  return *plan_;
}

std::string RunningPlan::path() const {
  std::string out = abstractPlan().name;
  for (const RunningPlan* p = parent_; p != nullptr; p = p->parent_) {
    out = p->abstractPlan().name + "/" + out;
  }
  return out;
}

}  // namespace knowteam::engine
