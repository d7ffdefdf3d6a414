#include "knowteam/engine/runtime/Snapshot.hpp"

#include <sstream>

namespace knowteam::engine {

nlohmann::json NodeSnapshot::toJson() const {
  nlohmann::json j = {{"kind", behaviour ? "behaviour" : "plan"},
                      {"id", id},
                      {"name", name},
                      {"status", engine::toString(status)},
                      {"failCount", failCount}};
  if (planTypeId) {
    j["planType"] = {{"id", *planTypeId}, {"name", planTypeName}};
  }
  if (entryPointId) {
    j["entryPoint"] = *entryPointId;
    j["task"] = task;
  }
  if (stateId) {
    j["state"] = {{"id", *stateId}, {"name", stateName}, {"kind", stateKind}};
  }
  if (!behaviour) {
    j["utility"] = utility;
  }
  if (!parameters.empty()) {
    j["parameters"] = parameters;
  }
  j["children"] = nlohmann::json::array();
  for (const auto& c : children) {
    j["children"].push_back(c.toJson());
  }
  return j;
}

nlohmann::json Snapshot::toJson() const {
  return {{"agent", agent.value()},
          {"role", role},
          {"iteration", iteration},
          {"time", toSeconds(time)},
          {"root", root ? root->toJson() : nlohmann::json(nullptr)}};
}

namespace {

void text(const NodeSnapshot& n, const std::string& indent, std::ostringstream& out) {
  out << indent << (n.behaviour ? "behaviour " : "plan ") << n.name;
  if (n.planTypeId) {
    out << " (from " << n.planTypeName << ")";
  }
  if (n.entryPointId) {
    out << " task " << n.task;
  }
  if (n.stateId) {
    out << " in " << n.stateName;
  }
  out << " [" << engine::toString(n.status);
  if (n.failCount > 0) {
    out << ", fails " << n.failCount;
  }
  out << "]\n";
  for (const auto& c : n.children) {
    text(c, indent + "  ", out);
  }
}

void states(const NodeSnapshot& n, std::vector<model::ElementId>& out) {
  if (n.stateId) {
    out.push_back(*n.stateId);
  }
  for (const auto& c : n.children) {
    states(c, out);
  }
}

}  // namespace

std::string Snapshot::toText() const {
  std::ostringstream out;
  if (root) {
    text(*root, "", out);
  }
  return out.str();
}

std::vector<model::ElementId> Snapshot::stateIds() const {
  std::vector<model::ElementId> out;
  if (root) {
    states(*root, out);
  }
  return out;
}

}  // namespace knowteam::engine
