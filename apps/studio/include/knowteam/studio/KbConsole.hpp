#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace knowteam::studio {

// One knowledge base and the command language of `knowteam kb` (add, ground, external, solve,
// filter, extend, ...; docs/USER_GUIDE.md). The CLI provides it, so the Studio library needs no
// copy of the language.
class KbBackend {
 public:
  virtual ~KbBackend() = default;
  // Runs one command (its text may span several lines, `CMD <<END ... END`); returns what it
  // printed. Throws knowteam::Error for a bad command, the knowledge base then unchanged.
  virtual std::string execute(const std::string& command) = 0;
};
using KbBackendFactory = std::function<std::unique_ptr<KbBackend>()>;

// The Studio's knowledge-base console: a history of the commands that succeeded, and undo, which
// replays the history without its last entry into a fresh knowledge base. Thread-safe.
class KbConsole {
 public:
  explicit KbConsole(KbBackendFactory factory);

  // {ok, output, error, history, statistics, models}
  nlohmann::json run(const std::string& command);
  nlohmann::json undo();
  nlohmann::json state();

 private:
  nlohmann::json describe(bool ok, const std::string& output, const std::string& error);
  std::string quietly(const std::string& command);

  KbBackendFactory factory_;
  std::unique_ptr<KbBackend> backend_;
  std::vector<std::string> history_;
  std::string lastModels_;
  std::mutex mutex_;
};

}  // namespace knowteam::studio
