#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "knowteam/wumpus/World.hpp"
#include "knowteam/wumpus/WorldGenerator.hpp"

namespace knowteam::wumpus {

// The thesis's experiment (§12.1): for each size and agent count, `worlds` random worlds, each
// played without and with knowledge sharing (a single agent only without: nobody to share with),
// so sizes 5,6 x agents 1-5 x 100 worlds gives 1800 runs.
struct ExperimentOptions {
  std::vector<int> sizes{5, 6};
  std::vector<int> agents{1, 2, 3, 4, 5};
  int worlds = 100;
  std::vector<bool> sharing{false, true};
  std::uint64_t seed = 1;
  Placement placement = Placement::Thesis;  // where gold and ladders may be drawn
  int threads = 2;
  int maxActionsPerAgent = 0;
  std::vector<std::string> clingoArgs;
  // Called after each run from the thread that ran it (serialise yourself), with done and total.
  std::function<void(std::size_t, std::size_t)> progress;
};

// Wumpi and traps per size, as the thesis's generator was configured: 5x5: 2-5 wumpi, 1-4
// traps; 6x6: 2-7 wumpi, 2-5 traps; other sizes scale the 6x6 ranges by area.
struct HazardRange {
  int minWumpi, maxWumpi, minTraps, maxTraps;
};
HazardRange hazardsFor(int size);

// The world the experiment plays as run `index` (0-based) of (size, agents) from `seed`, with
// the wumpi and traps drawn for it: the same for both sharing settings.
struct ExperimentWorld {
  World world;
  int wumpi = 0;
  int traps = 0;
};
ExperimentWorld experimentWorld(int size, int agents, int index, std::uint64_t seed,
                                Placement placement = Placement::Thesis);

struct RunRow {
  int world = 0;  // index within (size, agents)
  std::uint64_t worldSeed = 0;
  int size = 0;
  int agents = 0;
  bool sharing = false;
  int wumpi = 0;
  int traps = 0;
  std::string kind;  // classification of the world (thesis §11.1.2)
  bool solved = false;
  int leftWithGold = 0;
  int deaths = 0;
  std::vector<int> actions;  // per agent, by id
  std::vector<bool> gold;    // per agent: left with gold
  std::uint64_t informs = 0;
  double seconds = 0;
};

std::vector<RunRow> runExperiment(const ExperimentOptions& options);

void writeCsv(const std::vector<RunRow>& rows, const std::filesystem::path& path);

// One bar of thesis Figures 12.1-12.4.
struct SummaryRow {
  int size = 0;
  int agents = 0;
  bool sharing = false;
  int runs = 0;
  double solvedPercent = 0;               // Fig. 12.1
  double agentsWithGoldPercent = 0;       // Fig. 12.2
  double actionsMean = 0, actionsSd = 0;  // Fig. 12.3: actions of agents that left with gold
  int actionsCount = 0;
  double secondsMean = 0, secondsSd = 0;  // Fig. 12.4: runtime per world
};
std::vector<SummaryRow> summarise(const std::vector<RunRow>& rows);
std::string summaryTable(const std::vector<SummaryRow>& summary);  // Markdown
// fig12_1_solved.svg, fig12_2_agents.svg, fig12_3_actions.svg, fig12_4_runtime.svg in `dir`.
std::vector<std::filesystem::path> writePlots(const std::vector<SummaryRow>& summary,
                                              const std::filesystem::path& dir);

}  // namespace knowteam::wumpus
