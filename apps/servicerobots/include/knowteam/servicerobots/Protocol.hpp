#pragma once

#include <string>
#include <string_view>

#include "knowteam/servicerobots/Event.hpp"
#include "knowteam/servicerobots/Perception.hpp"
#include "knowteam/servicerobots/Simulator.hpp"
#include "knowteam/servicerobots/schemas/ServiceRobots.capnp.h"

namespace knowteam::servicerobots {

// The topics of schemas/ServiceRobots.capnp.
inline constexpr std::string_view kCommandTopic = "srsim/commands";
inline constexpr std::string_view kEventTopic = "srsim/events";
inline constexpr std::string_view kSnapshotTopic = "srsim/snapshot";
std::string agentTopic(int agentId);  // "srsim/agent/<id>"

// Between the C++ values and their Cap'n Proto messages. fromWire throws InputError for a
// message it cannot represent (an unknown enum value from a newer schema).
void toWire(const Command& command, schema::Command::Builder out);
Command fromWire(schema::Command::Reader in);

void toWire(const Perception& perception, std::uint64_t tick, schema::Perception::Builder out);
Perception fromWire(schema::Perception::Reader in);

void toWire(const CommandDone& done, std::uint64_t tick, schema::CommandResult::Builder out);
CommandDone fromWire(schema::CommandResult::Reader in);

// Every event but CommandDone (which goes to its agent as a CommandResult).
void toWire(const Event& event, schema::WorldEvent::Builder out);
Event fromWire(schema::WorldEvent::Reader in);

// The moving world as a whole (schema WorldSnapshot): for whoever joins late.
struct WorldState {
  std::uint64_t tick = 0;
  std::vector<Agent> agents;
  std::vector<Cup> cups;
  std::vector<Door> doors;
  std::vector<TransportTask> tasks;
};
WorldState worldState(const Simulator& simulator);
void toWire(const WorldState& state, schema::WorldSnapshot::Builder out);
WorldState fromWire(schema::WorldSnapshot::Reader in);

}  // namespace knowteam::servicerobots
