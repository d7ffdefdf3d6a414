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

// The Studio's knowledge-base console (the thesis's Knowledge Base Creator). Every call answers
// {ok, output, error, history, statistics, models, queries, target}.
class KbConsole {
 public:
  virtual ~KbConsole() = default;
  virtual nlohmann::json run(const std::string& command) = 0;
  // Takes back the last command that changed the knowledge base.
  virtual nlohmann::json undo() = 0;
  virtual nlohmann::json state() = 0;
};

// A knowledge base of the Studio's own: a history of the commands that succeeded, and undo, which
// replays the history without its last entry into a fresh knowledge base. Thread-safe.
class LocalKbConsole final : public KbConsole {
 public:
  explicit LocalKbConsole(KbBackendFactory factory);

  nlohmann::json run(const std::string& command) override;
  nlohmann::json undo() override;
  nlohmann::json state() override;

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
