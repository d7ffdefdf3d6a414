#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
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
// Handing a call over costs two thread wake-ups when both sides block (≈10 µs on the benchmark
// machine, as much as a whole small solve), so both sides spin briefly first: the caller for its
// result, the worker for the next call. A spin pauses the CPU for a few rounds and then yields
// it (on a busy machine the thread waited for may need this very core); it is bounded by `spin`
// and then blocks as before, so an idle knowledge base costs no CPU and a long call wastes at
// most `spin` of it.
class Worker {
 public:
  static constexpr std::chrono::nanoseconds kSpin = std::chrono::microseconds(50);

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
  std::thread thread_;
};

}  // namespace knowteam::kb
