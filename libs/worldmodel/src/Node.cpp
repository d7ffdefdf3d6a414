#include "knowteam/worldmodel/Node.hpp"

#include <fmt/format.h>

#include <cmath>

#include "knowteam/core/Error.hpp"

namespace knowteam::worldmodel {

Trigger Trigger::rate(double hz) {
  if (!std::isfinite(hz) || hz <= 0.0) {
    throw InputError(fmt::format("a node's rate must be a positive number of hertz, not {}", hz));
  }
  return Trigger(Kind::Rate, hz);
}

Duration Trigger::period() const {
  return kind_ == Kind::Rate ? fromSeconds(1.0 / hz_) : Duration::zero();
}

std::string Trigger::toString() const {
  switch (kind_) {
    case Kind::Rate:
      return fmt::format("rate {} Hz", hz_);
    case Kind::NewInput:
      return "new input";
    case Kind::OnDemand:
      return "on demand";
  }
  return "?";
}

engine::Blackboard& NodeContext::blackboard() {
  auto* board = host_.blackboard();
  if (!board) {
    throw StateError(
        "node '" + spec().name + "' writes the blackboard, but the world model has none",
        Location::ofElement("node " + spec().name));
  }
  return *board;
}

KnowledgeSink& NodeContext::knowledge() {
  auto* sink = host_.knowledge();
  if (!sink) {
    throw StateError(
        "node '" + spec().name + "' writes the knowledge base, but the world model has none",
        Location::ofElement("node " + spec().name));
  }
  return *sink;
}

}  // namespace knowteam::worldmodel
