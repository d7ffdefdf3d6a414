#include "knowteam/servicerobots/agent/KnowledgeConfig.hpp"

namespace knowteam::servicerobots::agent {

const char* toString(KnowledgeConfig config) {
  switch (config) {
    case KnowledgeConfig::Sensors:
      return "sensors";
    case KnowledgeConfig::Commonsense:
      return "commonsense";
    case KnowledgeConfig::Human:
      return "human";
    case KnowledgeConfig::Shared:
      return "shared";
  }
  return "?";
}

std::optional<KnowledgeConfig> parseKnowledgeConfig(std::string_view text) {
  for (auto c : allKnowledgeConfigs())
    if (text == toString(c))
      return c;
  if (text == "all")
    return KnowledgeConfig::Shared;
  return std::nullopt;
}

std::vector<KnowledgeConfig> allKnowledgeConfigs() {
  return {KnowledgeConfig::Sensors, KnowledgeConfig::Commonsense, KnowledgeConfig::Human,
          KnowledgeConfig::Shared};
}

}  // namespace knowteam::servicerobots::agent
