// knowteam plan run: one agent executes a plan hierarchy in step mode on simulated time.
#include "PlanRun.hpp"

#include "knowteam/core/Error.hpp"

namespace knowteam::cli {

void addPlanRunCommand(CLI::App& plan, RunOptions& options) {
  (void)plan;
  (void)options;
}

}  // namespace knowteam::cli
