#include "knowteam/solvers/csp/SeedClusters.hpp"

#include <algorithm>
#include <cmath>

namespace knowteam::solvers::csp {

namespace {

struct Building {
  std::vector<AgentId> agents;
  std::map<std::size_t, std::pair<double, std::size_t>> sums;  // sum and count per variable

  double mean(std::size_t index) const {
    const auto& [sum, count] = sums.at(index);
    return sum / static_cast<double>(count);
  }

  bool matches(const SeedVote& vote, double tolerance) const {
    bool common = false;
    for (const auto& [index, value] : vote.values) {
      if (sums.contains(index)) {
        common = true;
        if (std::abs(mean(index) - value) > tolerance) {
          return false;
        }
      }
    }
    return common;
  }

  void add(const SeedVote& vote) {
    agents.push_back(vote.agent);
    for (const auto& [index, value] : vote.values) {
      auto& [sum, count] = sums[index];
      sum += value;
      ++count;
    }
  }
};

}  // namespace

std::vector<SeedCluster> clusterSeeds(const std::vector<SeedVote>& votes, double tolerance) {
  std::vector<Building> building;
  for (const auto& vote : votes) {
    if (vote.values.empty()) {
      continue;
    }
    const auto it = std::find_if(building.begin(), building.end(),
                                 [&](const Building& b) { return b.matches(vote, tolerance); });
    if (it != building.end()) {
      it->add(vote);
    } else {
      building.emplace_back().add(vote);
    }
  }
  // Biggest first; among equal sizes the one with the lowest agent id, so that agents whose
  // proposals all differ still settle on one (that of the lowest id) in the next round.
  const auto lowest = [](const Building& b) {
    return *std::min_element(b.agents.begin(), b.agents.end());
  };
  std::stable_sort(building.begin(), building.end(), [&](const Building& a, const Building& b) {
    if (a.agents.size() != b.agents.size()) {
      return a.agents.size() > b.agents.size();
    }
    return lowest(a) < lowest(b);
  });
  std::vector<SeedCluster> out;
  out.reserve(building.size());
  for (const auto& b : building) {
    SeedCluster cluster{b.agents, {}};
    for (const auto& entry : b.sums) {
      cluster.values[entry.first] = b.mean(entry.first);
    }
    out.push_back(std::move(cluster));
  }
  return out;
}

}  // namespace knowteam::solvers::csp
