#include "knowteam/wumpus/Experiment.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include "knowteam/core/Error.hpp"
#include "knowteam/wumpus/Game.hpp"
#include "knowteam/wumpus/Solvability.hpp"
#include "knowteam/wumpus/WorldGenerator.hpp"

namespace knowteam::wumpus {

HazardRange hazardsFor(int size) {
  if (size <= 5)
    return {2, 5, 1, 4};
  if (size == 6)
    return {2, 7, 2, 5};
  const double f = double(size * size) / 36.0;
  return {2, std::max(2, int(7 * f)), 2, std::max(2, int(5 * f))};
}

namespace {

std::uint64_t mix(std::uint64_t x) {  // splitmix64: seeds of independent worlds
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

struct Job {
  int world, size, agents;
  bool sharing;
  std::uint64_t seed;
};

std::uint64_t worldSeed(std::uint64_t seed, int size, int agents, int index) {
  return mix(seed ^
             mix(std::uint64_t(size) << 32 | std::uint64_t(agents) << 16 | std::uint64_t(index)));
}

ExperimentWorld worldFromSeed(int size, int agents, std::uint64_t seed, Placement placement) {
  const auto range = hazardsFor(size);
  std::mt19937_64 rng(seed);
  GeneratorOptions g;
  g.size = size;
  g.agents = agents;
  g.placement = placement;
  g.wumpi = range.minWumpi + int(rng() % std::uint64_t(range.maxWumpi - range.minWumpi + 1));
  g.traps = range.minTraps + int(rng() % std::uint64_t(range.maxTraps - range.minTraps + 1));
  World world = generateWorld(g, rng());
  return {std::move(world), g.wumpi, g.traps};
}

}  // namespace

ExperimentWorld experimentWorld(int size, int agents, int index, std::uint64_t seed,
                                Placement placement) {
  return worldFromSeed(size, agents, worldSeed(seed, size, agents, index), placement);
}

std::vector<RunRow> runExperiment(const ExperimentOptions& o) {
  if (o.worlds <= 0)
    throw InputError("--worlds must be positive");
  std::vector<Job> jobs;
  for (int size : o.sizes) {
    for (int agents : o.agents) {
      for (int w = 0; w < o.worlds; ++w) {
        const std::uint64_t seed = worldSeed(o.seed, size, agents, w);
        for (bool sharing : o.sharing) {
          if (sharing && agents < 2)
            continue;  // nobody to share with (thesis Fig. 12.1)
          jobs.push_back({w, size, agents, sharing, seed});
        }
      }
    }
  }
  std::vector<RunRow> rows(jobs.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex errorMutex;
  std::string firstError;
  auto worker = [&] {
    AspAgentOptions agentOptions;
    agentOptions.clingoArgs = o.clingoArgs;
    AgentPool pool(agentOptions);
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      const Job& j = jobs[i];
      try {
        const auto [world, wumpi, traps] = worldFromSeed(j.size, j.agents, j.seed, o.placement);
        GameOptions game;
        game.sharing = j.sharing;
        game.maxActionsPerAgent = o.maxActionsPerAgent;
        const auto r = playGame(world, game, &pool);
        RunRow& row = rows[i];
        row.world = j.world;
        row.worldSeed = j.seed;
        row.size = j.size;
        row.agents = j.agents;
        row.sharing = j.sharing;
        row.wumpi = wumpi;
        row.traps = traps;
        row.kind = toString(classify(world).world);
        row.solved = r.solved;
        row.leftWithGold = r.leftWithGold();
        row.deaths = r.deaths();
        for (const auto& a : r.agents) {
          row.actions.push_back(a.actions);
          row.gold.push_back(a.leftWithGold);
        }
        row.informs = r.informs;
        row.seconds = r.seconds;
      } catch (const std::exception& e) {
        std::lock_guard lock(errorMutex);
        if (firstError.empty())
          firstError = e.what();
      }
      const std::size_t d = ++done;
      if (o.progress)
        o.progress(d, jobs.size());
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::max(1, o.threads); ++t)
    threads.emplace_back(worker);
  for (auto& t : threads)
    t.join();
  if (!firstError.empty())
    throw StateError("a run of the experiment failed: " + firstError);
  return rows;
}

void writeCsv(const std::vector<RunRow>& rows, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out)
    throw SystemError("cannot write the CSV file", Location(path.string()));
  out << "world,seed,size,agents,sharing,wumpi,traps,kind,solved,left_with_gold,deaths,actions,"
         "gold,informs,time_s\n";
  for (const auto& r : rows) {
    std::string actions, gold;
    for (std::size_t i = 0; i < r.actions.size(); ++i) {
      if (i) {
        actions += ';';
        gold += ';';
      }
      actions += std::to_string(r.actions[i]);
      gold += r.gold[i] ? '1' : '0';
    }
    out << r.world << ',' << r.worldSeed << ',' << r.size << ',' << r.agents << ','
        << (r.sharing ? "on" : "off") << ',' << r.wumpi << ',' << r.traps << ",\"" << r.kind
        << "\"," << (r.solved ? 1 : 0) << ',' << r.leftWithGold << ',' << r.deaths << ',' << actions
        << ',' << gold << ',' << r.informs << ',' << r.seconds << '\n';
  }
}

namespace {

void meanSd(const std::vector<double>& v, double& mean, double& sd) {
  mean = sd = 0;
  if (v.empty())
    return;
  for (double x : v)
    mean += x;
  mean /= double(v.size());
  for (double x : v)
    sd += (x - mean) * (x - mean);
  sd = v.size() > 1 ? std::sqrt(sd / double(v.size() - 1)) : 0;
}

}  // namespace

std::vector<SummaryRow> summarise(const std::vector<RunRow>& rows) {
  std::map<std::tuple<int, int, bool>, std::vector<const RunRow*>> groups;
  for (const auto& r : rows)
    groups[{r.size, r.agents, r.sharing}].push_back(&r);
  std::vector<SummaryRow> out;
  for (const auto& [key, runs] : groups) {
    SummaryRow s;
    std::tie(s.size, s.agents, s.sharing) = key;
    s.runs = int(runs.size());
    int solved = 0, gold = 0, agents = 0;
    std::vector<double> actions, seconds;
    for (const RunRow* r : runs) {
      solved += r->solved;
      gold += r->leftWithGold;
      agents += r->agents;
      seconds.push_back(r->seconds);
      for (std::size_t i = 0; i < r->actions.size(); ++i) {
        if (r->gold[i])
          actions.push_back(r->actions[i]);
      }
    }
    s.solvedPercent = 100.0 * solved / std::max(1, s.runs);
    s.agentsWithGoldPercent = 100.0 * gold / std::max(1, agents);
    meanSd(actions, s.actionsMean, s.actionsSd);
    s.actionsCount = int(actions.size());
    meanSd(seconds, s.secondsMean, s.secondsSd);
    out.push_back(s);
  }
  return out;
}

std::string summaryTable(const std::vector<SummaryRow>& summary) {
  std::ostringstream t;
  t << "| size | agents | sharing | runs | solved worlds % | agents with gold % | actions (mean ± "
       "sd, n) | runtime s (mean ± sd) |\n";
  t << "|---|---|---|---|---|---|---|---|\n";
  char buf[256];
  for (const auto& s : summary) {
    std::snprintf(buf, sizeof buf,
                  "| %dx%d | %d | %s | %d | %.1f | %.1f | %.1f ± %.1f (%d) | %.3f ± %.3f |\n",
                  s.size, s.size, s.agents, s.sharing ? "on" : "off", s.runs, s.solvedPercent,
                  s.agentsWithGoldPercent, s.actionsMean, s.actionsSd, s.actionsCount,
                  s.secondsMean, s.secondsSd);
    t << buf;
  }
  return t.str();
}

namespace {

// One figure: a panel per world size, bars per agent count, without (grey) and with (blue)
// sharing, optional error bars (standard deviation).
std::string barChart(const std::vector<SummaryRow>& summary, const std::string& title,
                     const std::string& unit, const std::function<double(const SummaryRow&)>& value,
                     const std::function<double(const SummaryRow&)>& error) {
  std::vector<int> sizes, agents;
  for (const auto& s : summary) {
    if (std::find(sizes.begin(), sizes.end(), s.size) == sizes.end())
      sizes.push_back(s.size);
    if (std::find(agents.begin(), agents.end(), s.agents) == agents.end())
      agents.push_back(s.agents);
  }
  std::sort(agents.begin(), agents.end());
  double top = 0;
  for (const auto& s : summary)
    top = std::max(top, value(s) + (error ? error(s) : 0));
  if (top <= 0)
    top = 1;
  const double nice = std::pow(10, std::floor(std::log10(top)));
  top = std::ceil(top / nice) * nice;
  const int panelW = 360, panelH = 260, left = 55, topMargin = 40, bottom = 40;
  const int width = int(sizes.size()) * (panelW + left) + 20,
            height = panelH + topMargin + bottom + 30;
  std::ostringstream svg;
  char buf[512];
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
         "fill='white'/>\n";
  svg << "<text x='" << width / 2 << "' y='18' text-anchor='middle' font-size='14'>" << title
      << "</text>\n";
  for (std::size_t p = 0; p < sizes.size(); ++p) {
    const int x0 = int(p) * (panelW + left) + left, y0 = topMargin;
    std::snprintf(buf, sizeof buf, "<text x='%d' y='%d' text-anchor='middle'>%dx%d</text>\n",
                  x0 + panelW / 2, y0 - 6, sizes[p], sizes[p]);
    svg << buf;
    for (int t = 0; t <= 5; ++t) {
      const double v = top * t / 5;
      const int y = y0 + panelH - int(panelH * t / 5);
      std::snprintf(buf, sizeof buf,
                    "<line x1='%d' y1='%d' x2='%d' y2='%d' stroke='#ddd'/><text x='%d' y='%d' "
                    "text-anchor='end'>%g</text>\n",
                    x0, y, x0 + panelW, y, x0 - 4, y + 4, v);
      svg << buf;
    }
    const double groupW = double(panelW) / double(agents.size());
    for (std::size_t g = 0; g < agents.size(); ++g) {
      const double gx = x0 + groupW * double(g);
      std::snprintf(buf, sizeof buf, "<text x='%.1f' y='%d' text-anchor='middle'>%d</text>\n",
                    gx + groupW / 2, y0 + panelH + 16, agents[g]);
      svg << buf;
      for (int sharing = 0; sharing < 2; ++sharing) {
        for (const auto& s : summary) {
          if (s.size != sizes[p] || s.agents != agents[g] || s.sharing != bool(sharing))
            continue;
          const double v = value(s), h = panelH * v / top;
          const double bx = gx + groupW * (0.15 + 0.35 * sharing), bw = groupW * 0.33;
          std::snprintf(buf, sizeof buf,
                        "<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='%s'><title>%d "
                        "agents, sharing "
                        "%s: %.2f %s</title></rect>\n",
                        bx, y0 + panelH - h, bw, h, sharing ? "#1f77b4" : "#999999", s.agents,
                        sharing ? "on" : "off", v, unit.c_str());
          svg << buf;
          if (error) {
            const double e = panelH * error(s) / top, cx = bx + bw / 2;
            std::snprintf(buf, sizeof buf,
                          "<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='black'/>\n", cx,
                          std::max(double(y0), y0 + panelH - h - e), cx,
                          std::min(double(y0 + panelH), y0 + panelH - h + e));
            svg << buf;
          }
        }
      }
    }
    std::snprintf(buf, sizeof buf,
                  "<line x1='%d' y1='%d' x2='%d' y2='%d' stroke='black'/><text x='%d' y='%d' "
                  "text-anchor='middle'>agents</text>\n",
                  x0, y0 + panelH, x0 + panelW, y0 + panelH, x0 + panelW / 2, y0 + panelH + 32);
    svg << buf;
  }
  svg << "<rect x='" << left << "' y='" << height - 18
      << "' width='10' height='10' fill='#999999'/><text x='" << left + 14 << "' y='" << height - 9
      << "'>without sharing</text>\n";
  svg << "<rect x='" << left + 130 << "' y='" << height - 18
      << "' width='10' height='10' fill='#1f77b4'/><text x='" << left + 144 << "' y='" << height - 9
      << "'>with knowledge sharing (Inform)</text>\n";
  svg << "<text x='12' y='" << topMargin + panelH / 2 << "' transform='rotate(-90 12 "
      << topMargin + panelH / 2 << ")' text-anchor='middle'>" << unit << "</text>\n</svg>\n";
  return svg.str();
}

}  // namespace

std::vector<std::filesystem::path> writePlots(const std::vector<SummaryRow>& summary,
                                              const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  struct Figure {
    const char* file;
    const char* title;
    const char* unit;
    std::function<double(const SummaryRow&)> value, error;
  };
  const std::vector<Figure> figures{
      {"fig12_1_solved.svg",
       "Solved worlds (cf. thesis Fig. 12.1)",
       "% of worlds",
       [](const SummaryRow& s) { return s.solvedPercent; },
       {}},
      {"fig12_2_agents.svg",
       "Agents that left with gold (cf. thesis Fig. 12.2)",
       "% of agents",
       [](const SummaryRow& s) { return s.agentsWithGoldPercent; },
       {}},
      {"fig12_3_actions.svg", "Actions of an agent that left with gold (cf. thesis Fig. 12.3)",
       "actions", [](const SummaryRow& s) { return s.actionsMean; },
       [](const SummaryRow& s) { return s.actionsSd; }},
      {"fig12_4_runtime.svg", "Runtime per world (cf. thesis Fig. 12.4)", "seconds",
       [](const SummaryRow& s) { return s.secondsMean; },
       [](const SummaryRow& s) { return s.secondsSd; }},
  };
  std::vector<std::filesystem::path> out;
  for (const auto& f : figures) {
    const auto path = dir / f.file;
    std::ofstream file(path, std::ios::trunc);
    if (!file)
      throw SystemError("cannot write the plot", Location(path.string()));
    file << barChart(summary, f.title, f.unit, f.value, f.error);
    out.push_back(path);
  }
  return out;
}

}  // namespace knowteam::wumpus
