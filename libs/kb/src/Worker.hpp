#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <type_traits>
#include <utility>

namespace knowteam::kb {

// One thread that runs the tasks handed to it one after the other. run() waits for the result
// (or rethrows the task's exception); a task that calls run() itself, e.g. a query callback that
// asks the knowledge base again, runs at once instead of deadlocking.
//
// Handing a call over costs two thread wake-ups when both sides block (tens of µs on the
// benchmark machine when its cores were idle, as much as a whole small solve), so both sides
// spin first: the worker for the next call (for `spin`), the caller for its result. The caller
// spins long enough for a call like the recent ones when they are short (twice their average,
// at least `spin`), so a cycle of a few hundred µs never blocks; for calls longer than
// kLongCall × `spin` it spins only `spin`, since one wake-up is then a small share of the call.
// A spin pauses the CPU for a few rounds and then yields it (on a busy machine the thread
// waited for may need this very core); then it blocks as before, so an idle knowledge base costs
// no CPU.
class Worker {
 public:
  static constexpr std::chrono::nanoseconds kSpin = std::chrono::microseconds(200);
  static constexpr int kLongCall = 10;

  // spin 0: always block (no spinning).
  explicit Worker(std::chrono::nanoseconds spin = kSpin);
  ~Worker();
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  bool onWorkerThread() const { return std::this_thread::get_id() == thread_.get_id(); }

  template <typename F>
  auto run(F&& task) -> std::invoke_result_t<F&> {
    using R = std::invoke_result_t<F&>;
    if (onWorkerThread()) {
      return task();
    }
    if constexpr (std::is_void_v<R>) {
      Call call([&task] { task(); });
      handOver(call);
    } else {
      std::optional<R> result;
      Call call([&task, &result] { result.emplace(task()); });
      handOver(call);
      return std::move(*result);
    }
  }

 private:
  // A call waiting on its caller's stack: the worker runs it, then marks it done. States: 0
  // pending, 1 done, 2 pending and the caller is blocked on `wake`.
  class CallBase {
   public:
    virtual void invoke() = 0;

    std::atomic<int> state{0};
    std::mutex mutex;
    std::condition_variable wake;
    std::exception_ptr error;

   protected:
    CallBase() = default;
    ~CallBase() = default;
  };

  template <typename Body>
  class Call final : public CallBase {
   public:
    explicit Call(Body body) : body_(std::move(body)) {}
    void invoke() override { body_(); }

   private:
    Body body_;
  };

  // Queues the call, waits until the worker has run it, and rethrows its exception.
  void handOver(CallBase& call);
  // How long a caller spins for its result before blocking (see the class comment).
  std::chrono::nanoseconds resultSpin() const;
  void loop();
  // Marks a call done and wakes its caller if it blocked; touches nothing of it afterwards.
  static void finish(CallBase& call);
  // Waits until the queue has a call or the worker is stopping; false when stopping and empty.
  bool waitForWork(std::unique_lock<std::mutex>& lock);

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<CallBase*> calls_;
  std::atomic<std::size_t> queued_{0};  // calls_.size(), readable without the lock while spinning
  std::atomic<bool> stopping_{false};   // set under mutex_; read by the idle spin without it
  std::chrono::nanoseconds spin_;
  // Average duration of the recent calls (moving, weight 1/8 for the newest), in ns; written by
  // the worker, read by callers.
  std::atomic<std::int64_t> recentCallNs_{0};
  std::thread thread_;
};

}  // namespace knowteam::kb
