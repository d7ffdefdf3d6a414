#include "Worker.hpp"

#include <algorithm>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace knowteam::kb {

namespace {

void relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// Spins until `ready()` or `spin` has passed: a few rounds of pause, then yielding the core.
template <typename Ready>
bool spinUntil(std::chrono::nanoseconds spin, Ready ready) {
  if (spin.count() <= 0) {
    return ready();
  }
  constexpr unsigned kPauseRounds = 64;
  const auto deadline = std::chrono::steady_clock::now() + spin;
  for (unsigned round = 0;; ++round) {
    if (ready()) {
      return true;
    }
    if (round < kPauseRounds) {
      relax();
      continue;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      return false;
    }
    std::this_thread::yield();
  }
}

}  // namespace

Worker::Worker(std::chrono::nanoseconds spin) : spin_(spin), thread_([this] { loop(); }) {}

Worker::~Worker() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void Worker::handOver(CallBase& call) {
  {
    std::lock_guard lock(mutex_);
    calls_.push_back(&call);
    queued_.store(calls_.size(), std::memory_order_release);
  }
  wake_.notify_one();  // no system call when the worker is spinning rather than waiting
  if (!spinUntil(resultSpin(), [&] { return call.state.load(std::memory_order_acquire) == 1; })) {
    std::unique_lock lock(call.mutex);
    int expected = 0;
    if (call.state.compare_exchange_strong(expected, 2, std::memory_order_acq_rel)) {
      call.wake.wait(lock, [&] { return call.state.load(std::memory_order_acquire) == 1; });
    }
  }
  if (call.error) {
    std::rethrow_exception(call.error);
  }
}

std::chrono::nanoseconds Worker::resultSpin() const {
  if (spin_.count() <= 0) {
    return spin_;
  }
  const auto recent = std::chrono::nanoseconds(recentCallNs_.load(std::memory_order_relaxed));
  if (recent > kLongCall * spin_) {
    return spin_;
  }
  return std::max(spin_, 2 * recent);
}

void Worker::finish(CallBase& call) {
  int expected = 0;
  if (call.state.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) {
    return;  // the caller is still spinning; it may destroy the call from now on
  }
  // The caller blocks on `wake` holding nothing but waiting for the mutex: it cannot return
  // before this lock is released, and nothing of the call is touched after that.
  std::lock_guard lock(call.mutex);
  call.state.store(1, std::memory_order_release);
  call.wake.notify_one();
}

bool Worker::waitForWork(std::unique_lock<std::mutex>& lock) {
  if (calls_.empty() && !stopping_) {
    lock.unlock();
    spinUntil(spin_, [this] { return queued_.load(std::memory_order_acquire) != 0 || stopping_; });
    lock.lock();
  }
  wake_.wait(lock, [this] { return stopping_ || !calls_.empty(); });
  return !calls_.empty();  // when stopping, every call handed in still runs
}

void Worker::loop() {
  for (;;) {
    CallBase* call = nullptr;
    {
      std::unique_lock lock(mutex_);
      if (!waitForWork(lock)) {
        return;
      }
      call = calls_.front();
      calls_.pop_front();
      queued_.store(calls_.size(), std::memory_order_release);
    }
    const auto start = std::chrono::steady_clock::now();
    try {
      call->invoke();
    } catch (...) {
      call->error = std::current_exception();
    }
    const std::int64_t took = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                  std::chrono::steady_clock::now() - start)
                                  .count();
    const std::int64_t recent = recentCallNs_.load(std::memory_order_relaxed);
    recentCallNs_.store(recent + (took - recent) / 8, std::memory_order_relaxed);
    finish(*call);
  }
}

}  // namespace knowteam::kb
