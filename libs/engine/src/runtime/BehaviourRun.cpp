#include "BehaviourRun.hpp"

namespace knowteam::engine {

BehaviourRun::BehaviourRun(std::unique_ptr<Behaviour> behaviour,
                           std::unique_ptr<BehaviourContext> context, BehaviourThreading threading)
    : behaviour_(std::move(behaviour)), context_(std::move(context)), threading_(threading) {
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
  behaviour_->initialise(*context_);
  nextDue_ = context_->startTime() + std::chrono::milliseconds(context_->behaviour().deferringMs);
  if (threading_ == BehaviourThreading::Threads) {
    thread_ = std::jthread([this](std::stop_token stop) { loop(stop); });
  }
}

void BehaviourRun::runOnce() {
  behaviour_->run(*context_);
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
  if (thread_.joinable()) {
    thread_.request_stop();
    thread_.join();
  }
  behaviour_->terminate(*context_);
}

}  // namespace knowteam::engine
