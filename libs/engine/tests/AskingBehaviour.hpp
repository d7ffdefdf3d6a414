#pragma once

// A behaviour that asks a registered solver for some variables every time it runs and keeps the
// last answer (tests of the general solver interface).
#include <atomic>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "knowteam/engine/runtime/Behaviour.hpp"

namespace knowteam::engine::testing {

struct Asker {
  Asker() = default;
  Asker(std::string s, std::vector<std::string> v)
      : solver(std::move(s)), variables(std::move(v)) {}
  std::string solver;
  std::vector<std::string> variables;
  std::mutex mutex;
  QueryResult last;
  std::atomic<int> answered{0};
  QueryResult get() {
    std::lock_guard lock(mutex);
    return last;
  }
};

class AskingBehaviour : public Behaviour {
 public:
  explicit AskingBehaviour(Asker& asker) : asker_(asker) {}
  void run(BehaviourContext& context) override {
    auto result = context.solve(Query{asker_.solver, asker_.variables});
    std::lock_guard lock(asker_.mutex);
    asker_.last = std::move(result);
    ++asker_.answered;
  }

 private:
  Asker& asker_;
};

}  // namespace knowteam::engine::testing
