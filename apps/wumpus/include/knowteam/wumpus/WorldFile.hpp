#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "knowteam/wumpus/World.hpp"

namespace knowteam::wumpus {

// The original simulator's world file (.wwf, JSON; docs/formats/wwf.md): playGroundSize,
// wumpusCount, trapCount, agentHasArrow, and playground[], one tile per cave with x, y, hasTrap,
// hasGold, hasStench, hasBreeze, isStartpoint, startAgentID, movableType ("NONE", "WUMPUS",
// "AGENT"), agentHeading ("UP", "RIGHT", "DOWN", "LEFT") and agentId.
//
// Reading refuses anything it cannot use with an InputError naming the file, the line and column
// (for JSON syntax) or the tile and field (for content), and checks constraints 1-7.
// hasStench and hasBreeze are derived from the wumpi and traps and not trusted when read.
World parseWorldFile(std::string_view json, const std::string& origin = "<wwf>");
World loadWorldFile(const std::filesystem::path& path);
std::string worldFileText(const World& world);  // pretty-printed JSON
void saveWorldFile(const World& world, const std::filesystem::path& path);

}  // namespace knowteam::wumpus
