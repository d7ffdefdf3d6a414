#include "knowteam/dialogue/OpenDialogues.hpp"

namespace knowteam::dialogue {

OpenDialogues::~OpenDialogues() {
  std::map<std::uint64_t, Entry> left;
  {
    std::lock_guard lock(mutex_);
    left.swap(open_);
  }
  for (auto& [id, entry] : left) {
    entry.timeout.cancel();
    entry.promise.set_exception(std::make_exception_ptr(
        StateError("dialogue " + std::to_string(id) + " closed before its reply arrived")));
  }
}

std::future<SpeechAct> OpenDialogues::open(std::uint64_t requestId, Duration timeout) {
  std::lock_guard lock(mutex_);
  if (open_.count(requestId)) {
    throw StateError("dialogue " + std::to_string(requestId) + " is already open");
  }
  Entry& entry = open_[requestId];
  auto future = entry.promise.get_future();
  entry.timeout =
      clock_.startTimer(clock_.now() + timeout, [this, requestId] { expire(requestId); });
  return future;
}

void OpenDialogues::expire(std::uint64_t requestId) {
  std::promise<SpeechAct> promise;
  {
    std::lock_guard lock(mutex_);
    auto it = open_.find(requestId);
    if (it == open_.end()) {
      return;
    }
    promise = std::move(it->second.promise);
    it->second.timeout.detach();  // we are inside its callback
    open_.erase(it);
  }
  promise.set_exception(std::make_exception_ptr(
      DialogueTimeout("no reply to speech act " + std::to_string(requestId) + " in time")));
}

bool OpenDialogues::resolve(const SpeechAct& reply) {
  std::promise<SpeechAct> promise;
  {
    std::lock_guard lock(mutex_);
    auto it = open_.find(reply.answers);
    if (it == open_.end()) {
      return false;
    }
    it->second.timeout.cancel();
    promise = std::move(it->second.promise);
    open_.erase(it);
  }
  promise.set_value(reply);
  return true;
}

std::size_t OpenDialogues::size() const {
  std::lock_guard lock(mutex_);
  return open_.size();
}

}  // namespace knowteam::dialogue
