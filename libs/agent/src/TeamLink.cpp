#include "TeamLink.hpp"

namespace knowteam::agent {

void TeamLink::send(const engine::TeamMessage& message) {
  engine::TeamChannel* channel = nullptr;
  {
    std::lock_guard lock(mutex_);
    channel = channel_;
  }
  if (channel != nullptr) {
    channel->send(message);
  }
}

void TeamLink::setReceiver(Receiver receiver) {
  std::lock_guard lock(mutex_);
  receiver_ = std::move(receiver);
  if (channel_ != nullptr) {
    channel_->setReceiver(receiver_);
  }
}

void TeamLink::open(engine::TeamChannel& channel) {
  std::lock_guard lock(mutex_);
  channel_ = &channel;
  if (receiver_) {
    channel_->setReceiver(receiver_);
  }
}

}  // namespace knowteam::agent
