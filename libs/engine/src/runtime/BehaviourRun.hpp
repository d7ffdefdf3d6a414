#pragma once

#include <memory>
#include <thread>

#include "BehaviourPool.hpp"
#include "knowteam/engine/runtime/Behaviour.hpp"
#include "knowteam/engine/runtime/EngineOptions.hpp"

namespace knowteam::engine {

// One start of a behaviour: its instance, context and (in thread mode) its thread. run() is
// called at the behaviour's frequency until it reports an outcome or is stopped; frequency 0
// calls it once. Deferring delays the first call.
class BehaviourRun {
 public:
  // `pool` is used (and must outlive the run) in BehaviourThreading::Pool.
  BehaviourRun(std::unique_ptr<Behaviour> behaviour, std::unique_ptr<BehaviourContext> context,
               BehaviourThreading threading, BehaviourPool* pool = nullptr);
  ~BehaviourRun();
  BehaviourRun(const BehaviourRun&) = delete;
  BehaviourRun& operator=(const BehaviourRun&) = delete;

  void start();
  // Inline mode: calls run() if it is due. Thread mode: nothing.
  void poll(TimePoint now);
  // Stops the thread (if any) and calls terminate(). Idempotent.
  void stop();
  bool active() const { return started_ && !stopped_; }
  int outcome() const { return context_->outcome(); }
  BehaviourContext& context() { return *context_; }

 private:
  void runOnce();
  void loop(std::stop_token stop);
  std::optional<TimePoint> poolStep();

  std::unique_ptr<Behaviour> behaviour_;
  std::unique_ptr<BehaviourContext> context_;
  BehaviourThreading threading_;
  Duration period_{};  // zero: once
  TimePoint nextDue_{};
  bool started_ = false;
  bool stopped_ = false;
  bool done_ = false;  // inline: run once and finished
  std::jthread thread_;
  BehaviourPool* pool_ = nullptr;
  std::uint64_t poolJob_ = 0;
};

}  // namespace knowteam::engine
