#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/core/Time.hpp"
#include "knowteam/engine/model/ElementId.hpp"
#include "knowteam/engine/runtime/PlanStatus.hpp"

namespace knowteam::engine {

// A copy of one running-plan node for monitors: plain values, safe to keep and send.
struct NodeSnapshot {
  bool behaviour = false;
  model::ElementId id = 0;
  std::string name;
  std::optional<model::ElementId> planTypeId;
  std::string planTypeName;
  std::optional<model::ElementId> entryPointId;
  std::string task;
  std::optional<model::ElementId> stateId;
  std::string stateName;
  std::string stateKind;
  PlanStatus status = PlanStatus::Running;
  int failCount = 0;
  double utility = 0.0;
  nlohmann::json parameters = nlohmann::json::object();
  std::vector<NodeSnapshot> children;

  nlohmann::json toJson() const;
};

// The agent's running-plan tree at one iteration.
struct Snapshot {
  AgentId agent;
  std::string role;
  std::uint64_t iteration = 0;
  TimePoint time{};
  std::optional<NodeSnapshot> root;

  nlohmann::json toJson() const;
  // An indented tree, one node a line.
  std::string toText() const;
  // Ids of the states the agent occupies, top-down (PlanTreeInfo's content).
  std::vector<model::ElementId> stateIds() const;
};

}  // namespace knowteam::engine
