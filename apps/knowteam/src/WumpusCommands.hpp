#pragma once

#include <CLI/CLI.hpp>

namespace knowteam::cli {

// `knowteam wumpus serve | agent | view`: the simulator and agents over the middleware, and the
// view of a recorded run (WumpusNetCommands.cpp).
void addWumpusNetCommands(CLI::App& wumpus);

}  // namespace knowteam::cli
