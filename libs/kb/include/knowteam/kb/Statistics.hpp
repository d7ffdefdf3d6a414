#pragma once

#include <cstdint>
#include <string>

namespace knowteam::kb {

struct Statistics {
  double groundSeconds = 0;  // wall time in ground(), all calls
  double solveSeconds = 0;   // wall time in solve(), all calls
  std::uint64_t groundCalls = 0;
  // Grounding steps done by grounding the whole live program anew in one step, because the new
  // step defined atoms that rules grounded earlier read (the rest are steps of their own).
  std::uint64_t oneStepGroundings = 0;
  std::uint64_t solveCalls = 0;
  std::uint64_t atoms = 0;             // symbolic atoms clingo knows
  std::uint64_t rules = 0;             // rules of the ground program (clingo's problem.lp.rules)
  std::uint64_t externals = 0;         // externals assigned and not released
  std::uint64_t sections = 0;          // program sections with text added and still live
  std::uint64_t releasedSections = 0;  // sections of removed queries still held by clingo
  std::uint64_t compactions = 0;
  std::uint64_t journalSnapshots =
      0;                            // times the journal was replaced by a snapshot of what is live
  std::uint64_t filterQueries = 0;  // registered
  std::uint64_t extensionQueries = 0;  // registered (active or off)

  // One "name value" pair per line, in a fixed order.
  std::string toString() const;
};

}  // namespace knowteam::kb
