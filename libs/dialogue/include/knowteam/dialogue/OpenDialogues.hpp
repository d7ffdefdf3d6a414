#pragma once

#include <cstdint>
#include <future>
#include <map>
#include <mutex>

#include "knowteam/core/Clock.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"

namespace knowteam::dialogue {

// No reply arrived in time.
class DialogueTimeout : public StateError {
 public:
  using StateError::StateError;
};

// The dialogues an agent has opened and waits on: each request's id, a promise for its reply,
// and a timeout on the Clock. Replies are matched by the id they answer, so any number of
// dialogues run at once. Thread-safe.
class OpenDialogues {
 public:
  explicit OpenDialogues(Clock& clock) : clock_(clock) {}
  ~OpenDialogues();
  OpenDialogues(const OpenDialogues&) = delete;
  OpenDialogues& operator=(const OpenDialogues&) = delete;

  // The future holds the reply, or DialogueTimeout once `timeout` has passed on the clock.
  std::future<SpeechAct> open(std::uint64_t requestId, Duration timeout);
  // Hands a reply to the dialogue it answers. False if none is open for it (late or unknown).
  bool resolve(const SpeechAct& reply);
  std::size_t size() const;

 private:
  struct Entry {
    std::promise<SpeechAct> promise;
    Timer timeout;
  };
  void expire(std::uint64_t requestId);

  Clock& clock_;
  mutable std::mutex mutex_;
  std::map<std::uint64_t, Entry> open_;
};

}  // namespace knowteam::dialogue
