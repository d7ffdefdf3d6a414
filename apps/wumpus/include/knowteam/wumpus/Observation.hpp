#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"
#include "knowteam/wumpus/Geometry.hpp"

namespace knowteam::wumpus {

// What one agent tells its team (thesis §12.1, knowledge-based cooperation): what it perceived
// in a cave, where an arrow flew (no living wumpus there any more), where it died.
struct Observation {
  enum class Kind { Perceived, ArrowPassed, Died };
  Kind kind = Kind::Perceived;
  Cell cell;
  bool stench = false;
  bool breeze = false;
  bool glitter = false;
  std::uint64_t turn = 0;  // when; a later perception of a cave replaces an earlier one
  friend bool operator==(const Observation&, const Observation&) = default;
};

// As ASP facts: perceived(X,Y,Stench,Breeze,Glitter,Turn). arrow_passed(X,Y). died(X,Y).
std::string toFacts(const std::vector<Observation>& observations);
// Parses such facts with clingo's parser; throws InputError naming the fact it cannot use.
std::vector<Observation> parseFacts(std::string_view text);

// The Inform speech act (libs/dialogue) that carries observations from `sender` to `receivers`.
dialogue::SpeechAct makeInform(AgentId sender, const std::vector<AgentId>& receivers,
                               const std::vector<Observation>& observations, std::uint64_t id,
                               std::int64_t timeNs);
// The observations in an Inform; InputError for any other act.
std::vector<Observation> observationsOf(const dialogue::SpeechAct& act);

}  // namespace knowteam::wumpus
