#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "knowteam/core/Error.hpp"

namespace knowteam::agent {

// Everything that stops an agent's plugins and plans from starting, all at once: each problem on
// a line of its own (a plugin's problem starts with its file; an element without an
// implementation names its kind, name, id and file), then the plugins that were given.
class PluginError : public InputError {
 public:
  PluginError(std::vector<std::string> problems, std::vector<std::filesystem::path> plugins);

  const std::vector<std::string>& problems() const { return problems_; }
  const std::vector<std::filesystem::path>& plugins() const { return plugins_; }

 private:
  std::vector<std::string> problems_;
  std::vector<std::filesystem::path> plugins_;
};

}  // namespace knowteam::agent
