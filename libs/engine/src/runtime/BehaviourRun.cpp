#include "BehaviourRun.hpp"

namespace knowteam::engine {

BehaviourRun::BehaviourRun(std::unique_ptr<Behaviour> behaviour,
                           std::unique_ptr<BehaviourContext> context, BehaviourThreading threading,
                           BehaviourPool* pool)
    : behaviour_(std::move(behaviour)),
      context_(std::move(context)),
      threading_(threading),
      pool_(pool) {
  const int frequency = context_->behaviour().frequency;
  if (frequency > 0) {
    period_ = std::chrono::duration_cast<Duration>(std::chrono::duration<double>(1.0 / frequency));
  }
}

BehaviourRun::~BehaviourRun() {
  stop();
}

void BehaviourRun::start() {
  started_ = true;
  try {
    behaviour_->initialise(*context_);
  } catch (const std::exception& e) {
    context_->fail(std::string("initialise() threw: ") + e.what());
    return;
  }
  nextDue_ = context_->startTime() + std::chrono::milliseconds(context_->behaviour().deferringMs);
  if (threading_ == BehaviourThreading::Threads) {
    thread_ = std::jthread([this](std::stop_token stop) { loop(stop); });
  } else if (threading_ == BehaviourThreading::Pool && pool_ != nullptr) {
    poolJob_ = pool_->add(nextDue_, [this] { return poolStep(); });
  }
}

// One call on a pool thread; the next due time, or nothing when done.
std::optional<TimePoint> BehaviourRun::poolStep() {
  if (outcome() != 0) {
    return std::nullopt;
  }
  runOnce();
  if (period_ == Duration::zero() || outcome() != 0) {
    return std::nullopt;
  }
  nextDue_ += period_;
  const TimePoint now = context_->clock().now();
  if (nextDue_ <= now) {
    nextDue_ = now + period_;
  }
  return nextDue_;
}

// A behaviour that throws has failed (BAbort follows), with what it threw as the reason; it
// never takes the engine or its thread down.
void BehaviourRun::runOnce() {
  try {
    behaviour_->run(*context_);
  } catch (const std::exception& e) {
    context_->fail(std::string("run() threw: ") + e.what());
  } catch (...) {
    context_->fail("run() threw something that is no std::exception");
  }
  ++context_->runs_;
}

void BehaviourRun::poll(TimePoint now) {
  if (threading_ != BehaviourThreading::Inline || !active() || done_ || outcome() != 0 ||
      now < nextDue_) {
    return;
  }
  runOnce();
  if (period_ == Duration::zero()) {
    done_ = true;
    return;
  }
  nextDue_ += period_;
  if (nextDue_ <= now) {
    nextDue_ = now + period_;  // fell behind: skip the missed calls
  }
}

void BehaviourRun::loop(std::stop_token stop) {
  Clock& clock = context_->clock();
  if (!clock.sleepUntil(nextDue_, stop)) {
    return;
  }
  while (!stop.stop_requested() && outcome() == 0) {
    runOnce();
    if (period_ == Duration::zero()) {
      return;
    }
    nextDue_ += period_;
    if (!clock.sleepUntil(nextDue_, stop)) {
      return;
    }
  }
}

void BehaviourRun::stop() {
  if (!started_ || stopped_) {
    return;
  }
  stopped_ = true;
  context_->requestStop();
  if (thread_.joinable()) {
    thread_.request_stop();
    thread_.join();
  }
  if (poolJob_ != 0) {
    pool_->remove(poolJob_);
    poolJob_ = 0;
  }
  try {
    behaviour_->terminate(*context_);
  } catch (...) {  // terminating anyway; the outcome is decided already
  }
}

}  // namespace knowteam::engine
