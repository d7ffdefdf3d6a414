#include "knowteam/agent/PluginError.hpp"

namespace knowteam::agent {

namespace {

std::string compose(const std::vector<std::string>& problems,
                    const std::vector<std::filesystem::path>& plugins) {
  std::string text = std::to_string(problems.size()) +
                     " problem(s) with the plugins and the implementations the plans need; "
                     "nothing was started:";
  for (const auto& p : problems) {
    text += "\n  " + p;
  }
  if (plugins.empty()) {
    text += "\nno plugins were given";
  } else {
    text += "\nplugins given (none was kept):";
    for (const auto& p : plugins) {
      text += "\n  " + p.string();
    }
  }
  return text;
}

}  // namespace

PluginError::PluginError(std::vector<std::string> problems,
                         std::vector<std::filesystem::path> plugins)
    : InputError(compose(problems, plugins)),
      problems_(std::move(problems)),
      plugins_(std::move(plugins)) {}

}  // namespace knowteam::agent
