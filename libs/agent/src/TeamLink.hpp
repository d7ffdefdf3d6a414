#pragma once

#include <mutex>

#include "knowteam/engine/team/TeamChannel.hpp"

namespace knowteam::agent {

// The engine's team channel until the agent opens its sockets: the engine is built (and checked)
// against this link before anything is bound; open() attaches the real channel and hands it the
// engine's receiver. Before that, what the engine sends goes nowhere, as on a link still coming up.
class TeamLink final : public engine::TeamChannel {
 public:
  void send(const engine::TeamMessage& message) override;
  void setReceiver(Receiver receiver) override;
  // Not owned; must outlive the link's use (the agent tears the engine down first).
  void open(engine::TeamChannel& channel);

 private:
  std::mutex mutex_;
  Receiver receiver_;
  engine::TeamChannel* channel_ = nullptr;
};

}  // namespace knowteam::agent
