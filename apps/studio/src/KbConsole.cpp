#include "knowteam/studio/KbConsole.hpp"

#include <sstream>

#include "knowteam/core/Error.hpp"

namespace knowteam::studio {

using nlohmann::json;

LocalKbConsole::LocalKbConsole(KbBackendFactory factory)
    : factory_(std::move(factory)), backend_(factory_()) {}

std::string LocalKbConsole::quietly(const std::string& command) {
  try {
    return backend_->execute(command);
  } catch (const Error& e) {
    return std::string("(") + e.what() + ")";
  }
}

json LocalKbConsole::describe(bool ok, const std::string& output, const std::string& error) {
  json queries = json::array();
  std::istringstream lines(quietly("queries"));
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty())
      queries.push_back(line);
  }
  return {{"ok", ok},
          {"output", output},
          {"error", error},
          {"history", history_},
          {"statistics", quietly("stats")},
          {"models", lastModels_},
          {"queries", queries},
          {"target", "a knowledge base in the Studio"}};
}

json LocalKbConsole::run(const std::string& command) {
  std::lock_guard lock(mutex_);
  try {
    std::string output = backend_->execute(command);
    history_.push_back(command);
    const auto first = command.substr(0, command.find_first_of(" \n"));
    if (first == "solve" || first == "models")
      lastModels_ = output;
    return describe(true, output, "");
  } catch (const Error& e) {
    return describe(false, "", e.what());
  }
}

json LocalKbConsole::undo() {
  std::lock_guard lock(mutex_);
  if (history_.empty())
    return describe(false, "", "nothing to undo");
  history_.pop_back();
  auto fresh = factory_();
  std::string models;
  for (const auto& command : history_) {
    // Every command here succeeded before, so it succeeds again on a fresh knowledge base.
    const std::string output = fresh->execute(command);
    const auto first = command.substr(0, command.find_first_of(" \n"));
    if (first == "solve" || first == "models")
      models = output;
  }
  backend_ = std::move(fresh);
  lastModels_ = models;
  return describe(true, "undone", "");
}

json LocalKbConsole::state() {
  std::lock_guard lock(mutex_);
  return describe(true, "", "");
}

}  // namespace knowteam::studio
