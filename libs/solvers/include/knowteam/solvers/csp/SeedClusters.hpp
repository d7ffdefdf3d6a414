#pragma once

#include <cstddef>
#include <map>
#include <vector>

#include "knowteam/core/AgentId.hpp"

namespace knowteam::solvers::csp {

// What one agent proposes: its values for some variables (by index).
struct SeedVote {
  AgentId agent;
  std::map<std::size_t, double> values;
};

// Similar proposals, merged: the agents in it and the mean of their values per variable.
struct SeedCluster {
  std::vector<AgentId> agents;
  std::map<std::size_t, double> values;
};

// Clusters the votes for consensus in the team (as ALICA's result store does): a vote joins the
// first cluster whose means it matches within `tolerance` on every variable both have (at least
// one), else it starts one. Clusters come back biggest first; among equal sizes the one with the
// lowest agent id first, so that a team whose proposals all differ settles on one. Deterministic.
std::vector<SeedCluster> clusterSeeds(const std::vector<SeedVote>& votes, double tolerance);

}  // namespace knowteam::solvers::csp
