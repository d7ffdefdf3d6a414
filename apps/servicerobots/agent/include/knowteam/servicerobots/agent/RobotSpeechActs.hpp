#pragma once

#include <clingo.hh>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/dialogue/Identity.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"
#include "knowteam/servicerobots/Event.hpp"

namespace knowteam::servicerobots::agent {

// The vocabulary of the service robots' speech acts (thesis §9.2, §12.2; libs/dialogue):
//  - Command  task "transport" {task, human, colour, x, y, area, given}: a human's transport task,
//             queued by the robot's DialogueManager and acknowledged;
//  - Inform   ASP text a teacher teaches the knowledge base ("likely(workroom, 100000).");
//  - Inform   cup sightings between teammates, one fact a line: cupAt(Cup,Colour,X,Y). gone(Cup).
//             (the shared predicates teammates may inform about);
//  - Query    "seen(wildcard,blue,wildcard,wildcard,wildcard)": where a teammate last saw cups of
//             a colour, answered with seen(Cup,Colour,X,Y,Tick) literals (Tick: simulator tick).

// Robots are AgentId(robot id); the department's dispatcher (human 0) and the map's humans are
// humanAgentId(id).
inline AgentId robotAgentId(int robotId) {
  return AgentId(static_cast<std::uint64_t>(robotId));
}
AgentId humanAgentId(int humanId);  // AgentId::fromName("human<id>")

// The predicates a teammate may inform a robot about (AccessPolicy::sharedPredicates).
std::vector<std::string> sharedSightingPredicates();  // {"cupAt/4", "gone/1"}

dialogue::Task transportCommand(const TransportTask& task);
// Throws InputError naming the parameter for a task that is no transport task.
TransportTask parseTransportCommand(const dialogue::Task& task);

// The templates of the query "where were cups of this colour last seen".
std::string sightingQuery(CupColour colour);
// Whether a filter query asks only for seen/5 literals.
bool isSightingQuery(const std::string& templates);
// seen(Cup,Colour,X,Y,Tick)
Clingo::Symbol seenLiteral(int cupId, CupColour colour, Cell cell, std::uint64_t tick);
Clingo::Symbol goneLiteral(int cupId);

// A seen/5 literal read back; nullopt for anything else.
struct SeenCup {
  int cupId = 0;
  CupColour colour = CupColour::Blue;
  Cell cell;
  std::uint64_t tick = 0;
};
std::optional<SeenCup> parseSeen(Clingo::Symbol literal);

// Who a participant is, for the dialogue manager (the transport proves it: sealed acts over the
// middleware, or the experiment's own process).
dialogue::Peer robotPeer(int robotId);
dialogue::Peer humanPeer(int humanId);

}  // namespace knowteam::servicerobots::agent
