#pragma once

// Between the simulator's types and the protocol's Cap'n Proto messages (schemas/Wumpus.capnp).
#include "knowteam/wumpus/Simulator.hpp"
#include "knowteam/wumpus/schemas/Wumpus.capnp.h"

namespace knowteam::wumpus::protocol {

inline schema::Heading toWire(Heading h) {
  return static_cast<schema::Heading>(static_cast<int>(h));
}
inline Heading fromWire(schema::Heading h) {
  return static_cast<Heading>(static_cast<int>(h) & 3);
}
inline schema::Action toWire(Action a) {
  return static_cast<schema::Action>(static_cast<int>(a));
}
inline std::optional<Action> fromWire(schema::Action a) {
  const int v = static_cast<int>(a);
  if (v < 0 || v > static_cast<int>(Action::Climb))
    return std::nullopt;
  return static_cast<Action>(v);
}

inline void toWire(const Perceptions& p, schema::Perceptions::Builder b) {
  b.setBreeze(p.breeze);
  b.setStench(p.stench);
  b.setGlitter(p.glitter);
  b.setScream(p.scream);
  b.setBump(p.bump);
}
inline Perceptions fromWire(schema::Perceptions::Reader r) {
  return {r.getBreeze(), r.getStench(), r.getGlitter(), r.getScream(), r.getBump()};
}

inline void toWire(const AgentState& a, schema::AgentStatus::Builder b) {
  b.setX(a.cell.x);
  b.setY(a.cell.y);
  b.setHeading(toWire(a.heading));
  b.setHasArrow(a.hasArrow);
  b.setHasGold(a.hasGold);
  b.setAlive(a.alive);
  b.setExited(a.exited);
  b.setExhausted(a.exhausted);
  b.setActions(static_cast<std::uint32_t>(a.actions));
}
inline AgentState fromWire(int id, schema::AgentStatus::Reader r) {
  AgentState a;
  a.id = id;
  a.cell = {r.getX(), r.getY()};
  a.heading = fromWire(r.getHeading());
  a.hasArrow = r.getHasArrow();
  a.hasGold = r.getHasGold();
  a.alive = r.getAlive();
  a.exited = r.getExited();
  a.exhausted = r.getExhausted();
  a.actions = static_cast<int>(r.getActions());
  return a;
}

inline std::string agentTopic(int id) {
  return "wumpus/agent/" + std::to_string(id);
}
constexpr const char* kServerTopic = "wumpus/server";
constexpr const char* kAllTopic = "wumpus/all";

}  // namespace knowteam::wumpus::protocol
