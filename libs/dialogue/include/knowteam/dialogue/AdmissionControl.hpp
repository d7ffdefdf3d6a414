#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "knowteam/core/Clock.hpp"
#include "knowteam/core/Logger.hpp"
#include "knowteam/dialogue/ActLog.hpp"
#include "knowteam/dialogue/Identity.hpp"
#include "knowteam/dialogue/RateLimiter.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"

namespace knowteam::dialogue {

struct AdmissionOptions {
  std::filesystem::path actLog;                // empty: remembered in memory only
  Duration window = std::chrono::minutes(10);  // how old a sealed act may be
  Duration skew = std::chrono::seconds(30);    // how far ahead of our wall clock it may be
  RateLimit rate;                              // per peer
  bool syncActLog = true;                      // fdatasync before a reply goes out
};

// What becomes of a request that arrives.
struct Admission {
  enum class Verdict {
    Admitted,     // hand it on, then tell answered() the reply before sending it
    Stale,        // outside the freshness window: drop it unanswered
    Duplicate,    // seen before: send `reply`, the original one, again
    RateLimited,  // over the sender's rate: refuse it, `reason` says why
  };
  Verdict verdict = Verdict::Admitted;
  std::optional<SpeechAct> reply;
  std::string reason;
};

// Decides which sealed acts from known peers an agent carries out, so that a captured act
// cannot be replayed and one peer cannot flood it: an act sealed outside the freshness window
// (on the agent's wall clock) is dropped; a request seen before inside it gets its original
// reply again from the ActLog, across restarts; a peer over its rate is refused. Thread-safe.
class AdmissionControl {
 public:
  AdmissionControl(const Clock& clock, WallClock wallClock, AdmissionOptions options,
                   Logger log = {});

  // For a request (answers == 0) from `from`, whose identity the transport has proven.
  // Freshness first, then the act log (a resend always gets its reply: a refusal for the rate
  // would contradict the reply its sender may not have heard yet), then the rate.
  Admission admitRequest(const SpeechAct& request, const Peer& from);
  // For a reply to one of our own requests: false (and counted) if it is stale.
  bool admitReply(const SpeechAct& reply, const Peer& from);
  // Remembers the reply to an admitted request; call before sending it. Throws SystemError if
  // the act log cannot be written (then do not send it: a reply must not outlive its record).
  void answered(const SpeechAct& request, const Peer& from, const SpeechAct& reply);

  std::uint64_t staleDropped() const { return staleDropped_.load(); }
  std::uint64_t duplicatesAnswered() const { return duplicatesAnswered_.load(); }
  std::uint64_t rateLimited() const { return rateLimited_.load(); }
  const ActLog& actLog() const { return actLog_; }

 private:
  // Why an act sealed at `timeNs` is outside the window at `nowNs`, or empty if it is inside.
  std::string staleness(std::int64_t timeNs, std::int64_t nowNs) const;
  std::string overRate(const Peer& from);

  WallClock wallClock_;
  AdmissionOptions options_;
  Logger log_;
  ActLog actLog_;
  RateLimiter rate_;
  std::mutex limitedMutex_;
  std::set<AgentId> limited_;  // over the rate now: warned once until they are admitted again
  std::atomic<std::uint64_t> staleDropped_{0};
  std::atomic<std::uint64_t> duplicatesAnswered_{0};
  std::atomic<std::uint64_t> rateLimited_{0};
};

}  // namespace knowteam::dialogue
