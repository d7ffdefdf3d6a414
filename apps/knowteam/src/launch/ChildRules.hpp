#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "knowteam/core/Time.hpp"

namespace knowteam::launch {

// What the launcher does when one member of the team ends (docs/formats/team-launch.md).
struct ChildRules {
  std::string name;  // its log prefix, unique in the team
  bool respawn = false;
  Duration respawnDelay = std::chrono::seconds(1);
  std::optional<std::uint64_t> maxRespawns;  // nullopt: no limit (as roslaunch and ros2 launch)
  bool required = false;                     // its end (for good) stops the team, exit 1
};

}  // namespace knowteam::launch
