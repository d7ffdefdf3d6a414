#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace knowteam::studio {

// The version of a view's state, which readers wait on instead of polling, so the browser's
// event stream gets each change once. It is guarded by its owner's mutex: call every member with
// that mutex held (waitNewer releases it while it waits).
class ChangeSignal {
 public:
  std::uint64_t version() const { return version_; }

  // Something changed: a newer version, and every waiting reader wakes.
  void changed() {
    ++version_;
    wake_.notify_all();
  }

  // Wakes every reader for good; false when it was closed already.
  bool close() {
    if (closed_) {
      return false;
    }
    closed_ = true;
    wake_.notify_all();
    return true;
  }

  // Waits until the version is above `seen`, the signal is closed or the timeout passed;
  // returns the version.
  std::uint64_t waitNewer(std::unique_lock<std::mutex>& lock, std::uint64_t seen,
                          std::chrono::milliseconds timeout) {
    wake_.wait_for(lock, timeout, [&] { return version_ > seen || closed_; });
    return version_;
  }

 private:
  std::condition_variable wake_;
  std::uint64_t version_ = 0;
  bool closed_ = false;
};

}  // namespace knowteam::studio
