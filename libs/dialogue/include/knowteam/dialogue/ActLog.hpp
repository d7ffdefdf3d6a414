#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/core/Logger.hpp"
#include "knowteam/core/RecordFile.hpp"
#include "knowteam/core/Time.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"

namespace knowteam::dialogue {

// The requests an agent accepted, per sender and act id, with the reply it sent, for as long as
// their sealed time is inside the freshness window: an act seen again (a resend, or a replay of
// captured bytes) gets its original reply and is not carried out again, also after a restart.
// Kept in a RecordFile (docs/formats/act-log.md) unless the path is empty; bounded by age: acts
// sealed before the window are forgotten, and the file is rewritten without them once they make
// up most of it. Thread-safe.
class ActLog {
 public:
  // Reads the file (a damaged one is kept aside, what was kept is logged) and forgets what is
  // older than `window` at `nowNs` (wall clock). `sync`: fdatasync every record of an act that
  // changes something (Informs, Commands, console runs) before its reply goes out.
  ActLog(std::filesystem::path path, Duration window, std::int64_t nowNs, bool sync = true,
         Logger log = {});

  // The reply sent the first time `sender` sent act `actId`, if it is still remembered.
  std::optional<SpeechAct> replyTo(AgentId sender, std::uint64_t actId) const;
  // Remembers the reply to `request`, sealed by `sender`; written before the caller sends it.
  void record(AgentId sender, const SpeechAct& request, const SpeechAct& reply, std::int64_t nowNs);
  // Forgets the acts sealed before nowNs - window.
  void forgetOld(std::int64_t nowNs);

  std::size_t size() const;
  // The latest wall-clock time the log was told of (also before a restart, from its records):
  // the window is never measured from earlier than this, should the wall clock step back.
  std::int64_t latestNs() const;
  std::uintmax_t fileBytes() const;  // 0 in memory
  const std::optional<std::string>& damage() const { return damage_; }

  // The file is rewritten when it is larger than this and more than twice what is remembered.
  static constexpr std::uintmax_t kCompactFromBytes = 1u << 20;

 private:
  using Key = std::pair<AgentId, std::uint64_t>;  // sender, act id
  struct Entry {
    std::int64_t sealedNs = 0;    // the request's timeNs
    std::int64_t recordedNs = 0;  // our wall clock when it was answered
    std::vector<std::byte> reply;
    std::size_t bytes = 0;  // of its record
  };
  static std::string payloadOf(const Key& key, const Entry& entry);
  void load(const std::filesystem::path& path, const RecordFileContents& contents);
  void remember(const Key& key, Entry entry);
  void forgetOldLocked(std::int64_t nowNs);
  void compactIfMostlyForgotten();

  Duration window_;
  Logger log_;
  mutable std::mutex mutex_;
  std::optional<RecordFile> file_;
  std::optional<std::string> damage_;
  std::map<Key, Entry> entries_;
  std::set<std::pair<std::int64_t, Key>> bySealedTime_;
  std::uintmax_t liveBytes_ = 0;
  std::uintmax_t retryCompactionAt_ = 0;  // bytes: after a failed rewrite, not before
  std::int64_t latestNs_ = 0;
};

}  // namespace knowteam::dialogue
