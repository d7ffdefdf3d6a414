#pragma once

#include <vector>

#include "knowteam/engine/io/PlanLoader.hpp"

namespace knowteam::servicerobots::agent {

// The plan files of apps/servicerobots/agent/plans as they were at build time (generated).
std::vector<engine::io::PlanText> embeddedTransportPlans();

}  // namespace knowteam::servicerobots::agent
