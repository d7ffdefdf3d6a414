#pragma once

#include <filesystem>
#include <string>

#include "knowteam/wumpus/Game.hpp"
#include "knowteam/wumpus/World.hpp"

namespace knowteam::wumpus {

// A recorded run as JSON: {"world": <.wwf object>, "turns": [...], "agents": [...]}, each turn
// with the agent, its action, what it perceived and its state afterwards; what the view steps
// through.
std::string replayJson(const World& world, const GameResult& result);
void writeReplay(const World& world, const GameResult& result, const std::filesystem::path& path);

// A self-contained HTML page that shows a replay it fetches from `replay.json` beside it: the
// grid, traps, wumpi, gold, ladders, agents with their headings, perceptions, and buttons and a
// slider to step through the turns.
const std::string& replayViewerHtml();

}  // namespace knowteam::wumpus
