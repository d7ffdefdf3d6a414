#pragma once

#include <CLI/CLI.hpp>

// Each group of subcommands lives in its own file and registers itself on the app here.
// A command's callback throws knowteam::Error for anything the user can fix; main() prints it.
namespace knowteam::cli {

void addAgentCommand(CLI::App& app);
void addCnCommands(CLI::App& app);
void addDialogueCommands(CLI::App& app);
void addKbCommands(CLI::App& app);
void addKeysCommands(CLI::App& app);
void addNetCommands(CLI::App& app);
void addPlanCommands(CLI::App& app);
void addSrsimCommands(CLI::App& app);
// Adds `experiment` to the srsim group (apps/servicerobots/agent).
void addSrsimExperimentCommand(CLI::App& srsim);
void addWumpusCommands(CLI::App& app);
void addStudioCommands(CLI::App& app);
void addLaunchCommand(CLI::App& app);  // src/launch/LaunchCommand.cpp

}  // namespace knowteam::cli
