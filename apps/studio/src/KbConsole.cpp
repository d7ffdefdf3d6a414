#include "knowteam/studio/KbConsole.hpp"

#include "knowteam/core/Error.hpp"

namespace knowteam::studio {

using nlohmann::json;

KbConsole::KbConsole(KbBackendFactory factory)
    : factory_(std::move(factory)), backend_(factory_()) {}

std::string KbConsole::quietly(const std::string& command) {
  try {
    return backend_->execute(command);
  } catch (const Error& e) {
    return std::string("(") + e.what() + ")";
  }
}

json KbConsole::describe(bool ok, const std::string& output, const std::string& error) {
  return {{"ok", ok},
          {"output", output},
          {"error", error},
          {"history", history_},
          {"statistics", quietly("stats")},
          {"models", lastModels_}};
}

json KbConsole::run(const std::string& command) {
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

json KbConsole::undo() {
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

json KbConsole::state() {
  std::lock_guard lock(mutex_);
  return describe(true, "", "");
}

}  // namespace knowteam::studio
