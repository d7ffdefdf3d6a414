// knowteam launch: a team of agents (and other programs) as child processes, as roslaunch and
// ros2 launch run nodes (docs/formats/team-launch.md).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "../Commands.hpp"
#include "LaunchFile.hpp"
#include "LogMux.hpp"
#include "StopSignals.hpp"
#include "Supervisor.hpp"
#include "knowteam/core/Time.hpp"

namespace knowteam::cli {

namespace {

struct LaunchOptions {
  std::string file;
  std::string color = "auto";
  double graceSeconds = 5;
  bool dryRun = false;
};

// This very binary, for `agent` and `studio`.
std::filesystem::path knowteamBinary() {
  return std::filesystem::read_symlink("/proc/self/exe");
}

// `text` as a shell would need it to read it back as one word.
std::string shellWord(const std::string& text) {
  const bool plain = !text.empty() && text.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_./:=@%+,-") == std::string::npos;
  if (plain) {
    return text;
  }
  std::string quoted = "'";
  for (const char c : text) {
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return quoted + "'";
}

// One line per process: its name, then what a shell would run.
void printPlan(const std::vector<launch::TeamMember>& members) {
  for (const auto& member : members) {
    std::cout << member.rules.name << ":";
    for (const auto& [name, value] : member.spec.env) {
      std::cout << " " << name << "=" << shellWord(value);
    }
    for (const auto& arg : member.spec.argv) {
      std::cout << " " << shellWord(arg);
    }
    std::cout << "\n";
  }
}

int runLaunch(const LaunchOptions& o) {
  const launch::ColorMode color = launch::parseColorMode(o.color);
  const launch::LaunchFile file = launch::readLaunchFile(o.file);
  auto members = launch::membersOf(file, knowteamBinary());
  if (o.dryRun) {
    printPlan(members);
    return 0;
  }
  launch::LogMux log(std::cout, std::cerr, launch::colorWanted(color, 1),
                     launch::colorWanted(color, 2));
  launch::StopSignals signals;
  launch::Supervisor supervisor(file.team, std::move(members), log, fromSeconds(o.graceSeconds));
  return supervisor.run(&signals);
}

}  // namespace

void addLaunchCommand(CLI::App& app) {
  auto o = std::make_shared<LaunchOptions>();
  auto* launch = app.add_subcommand(
      "launch",
      "Run a team of agents as child processes: output prefixed per agent, respawn, all stopped "
      "together on SIGINT/SIGTERM (docs/formats/team-launch.md)");
  launch->add_option("file", o->file, "Launch file (YAML)")->required()->check(CLI::ExistingFile);
  launch
      ->add_option("--color,--colour", o->color,
                   "Colour the prefixes: auto (on a terminal), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->capture_default_str();
  launch
      ->add_option("--grace-seconds", o->graceSeconds,
                   "On a stop, seconds between SIGINT and SIGKILL")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  launch->add_flag("--dry-run", o->dryRun,
                   "Check the launch file and print what would run, start nothing");
  launch->callback([o] {
    const int code = runLaunch(*o);
    if (code != 0) {
      throw CLI::RuntimeError(code);
    }
  });
}

}  // namespace knowteam::cli
