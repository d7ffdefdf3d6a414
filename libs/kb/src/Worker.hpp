#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <thread>
#include <type_traits>

namespace knowteam::kb {

// One thread that runs the tasks handed to it one after the other. run() waits for the result
// (or rethrows the task's exception); a task that calls run() itself, e.g. a query callback that
// asks the knowledge base again, runs at once instead of deadlocking.
class Worker {
 public:
  Worker();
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
    std::packaged_task<R()> packaged(std::forward<F>(task));
    auto future = packaged.get_future();
    post([&packaged] { packaged(); });
    return future.get();
  }

 private:
  void post(std::function<void()> task);
  void loop();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> tasks_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace knowteam::kb
