#include "knowteam/kb/Statistics.hpp"

#include <fmt/format.h>

namespace knowteam::kb {

std::string Statistics::toString() const {
  return fmt::format(
      "ground_seconds {:.6f}\nsolve_seconds {:.6f}\nground_calls {}\none_step_groundings "
      "{}\nsolve_calls {}\natoms {}\n"
      "rules {}\nexternals {}\nsections {}\nreleased_sections {}\ncompactions {}\n"
      "filter_queries {}\nextension_queries {}\njournal_snapshots {}\n",
      groundSeconds, solveSeconds, groundCalls, oneStepGroundings, solveCalls, atoms, rules,
      externals, sections, releasedSections, compactions, filterQueries, extensionQueries,
      journalSnapshots);
}

}  // namespace knowteam::kb
