#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ChildProcess.hpp"
#include "knowteam/dialogue/Identity.hpp"

namespace knowteam::test {

// What a record file (docs/formats/record-file.md) holds, as a test reads it after the fact.
struct RecordFileReading {
  std::vector<std::string> payloads;
  std::optional<std::string> damage;
};

// A fresh temporary directory with what `knowteam agent` needs: the agent's and the teacher's
// identities, a base program, a configuration with ipc:// sockets in the directory, and a
// subdirectory state/ for its journal and act log (the files a crash injector watches). Removed
// when the sandbox goes, unless KNOWTEAM_KEEP_CRASH_DIRS is set.
class AgentSandbox {
 public:
  AgentSandbox(const dialogue::Identity& agent, const dialogue::Identity& teacher);
  ~AgentSandbox();
  AgentSandbox(const AgentSandbox&) = delete;
  AgentSandbox& operator=(const AgentSandbox&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path stateDir() const { return dir_ / "state"; }
  std::filesystem::path journal() const { return stateDir() / "agent.journal"; }
  std::filesystem::path actLog() const { return stateDir() / "agent.journal.acts"; }
  std::string inbox() const { return "ipc://" + (dir_ / "inbox").string(); }
  std::string outbox() const { return "ipc://" + (dir_ / "outbox").string(); }

  // Starts `knowteam agent` here, its standard error into `logName`; `environment` is added to
  // its environment (the crash injector's variables), every other KNOWTEAM_CRASH_ variable and
  // LD_PRELOAD are left out.
  std::unique_ptr<ChildProcess> startAgent(const std::map<std::string, std::string>& environment,
                                           const std::string& logName) const;
  std::string log(const std::string& logName) const;

  // The act ids of the `teach` records in the knowledge-base journal, in order, and what
  // reading it found wrong.
  std::vector<std::uint64_t> taughtActIds(std::optional<std::string>* damage = nullptr) const;
  // The act ids of the act log's records, in order.
  std::vector<std::uint64_t> loggedActIds(std::optional<std::string>* damage = nullptr) const;

 private:
  std::filesystem::path dir_;
};

// A record file read with the header its first line holds.
RecordFileReading readRecordFile(const std::filesystem::path& file);

}  // namespace knowteam::test
