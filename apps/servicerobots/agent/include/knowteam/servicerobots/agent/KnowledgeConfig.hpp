#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace knowteam::servicerobots::agent {

// The knowledge configurations of thesis §12.2, each adding a source to the one before:
// sensors (the robot's own perceptions only), commonsense (+ ConceptNet's typical locations of
// cups), human (+ what the department's people teach), shared (+ cup sightings the teammates
// inform about). "all" names the same configuration as "shared": every source.
enum class KnowledgeConfig { Sensors, Commonsense, Human, Shared };

const char* toString(KnowledgeConfig config);  // "sensors", "commonsense", "human", "shared"
// Also accepts "all" (= Shared).
std::optional<KnowledgeConfig> parseKnowledgeConfig(std::string_view text);
std::vector<KnowledgeConfig> allKnowledgeConfigs();

inline bool usesCommonsense(KnowledgeConfig c) {
  return c != KnowledgeConfig::Sensors;
}
inline bool usesTeaching(KnowledgeConfig c) {
  return c == KnowledgeConfig::Human || c == KnowledgeConfig::Shared;
}
inline bool usesSharing(KnowledgeConfig c) {
  return c == KnowledgeConfig::Shared;
}

}  // namespace knowteam::servicerobots::agent
