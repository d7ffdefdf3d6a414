// wumpus_costs: where a single agent's actions go (issue 10, thesis Fig. 12.3). Plays the
// single-agent worlds of `knowteam wumpus experiment` (the same seeds, so the same worlds) with
// the ASP agent driven here, and splits every run's actions: turns, moves, moves back into
// caves already visited, actions after the grab against the fewest the agent's knowledge allowed,
// brave moves, shots, the actions of each goal (mode), and the fewest actions with full knowledge
// of the world. Prints a per-world CSV (--csv FILE) and a summary over the solved worlds; also the
// wall time per knowledge-base solve, so a change of the agent can be checked for speed.
//
//   wumpus_costs [--size 5] [--worlds 100] [--seed 1] [--csv FILE] [--agents 1]
//                [--placement thesis|original]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "knowteam/wumpus/AspAgent.hpp"
#include "knowteam/wumpus/Experiment.hpp"
#include "knowteam/wumpus/Simulator.hpp"
#include "knowteam/wumpus/Solvability.hpp"

using namespace knowteam::wumpus;

namespace {

// The fewest actions ladder -> gold, grab, -> ladder, climb through `open` (breadth-first over
// cave, heading and whether the gold is carried).
int fewestTour(const Spawn& s, Cell gold, const std::set<Cell>& open) {
  using State = std::tuple<Cell, Heading, bool>;
  std::map<State, int> dist{{{s.cell, s.heading, false}, 0}};
  std::deque<State> queue{{s.cell, s.heading, false}};
  while (!queue.empty()) {
    const auto [c, h, g] = queue.front();
    queue.pop_front();
    const int d = dist.at({c, h, g});
    if (g && c == s.cell)
      return d + 1;  // climb
    std::vector<State> next{{c, turnedLeft(h), g}, {c, turnedRight(h), g}};
    if (open.count(step(c, h)))
      next.push_back({step(c, h), h, g});
    if (!g && c == gold)
      next.push_back({c, h, true});
    for (const auto& n : next) {
      if (dist.emplace(n, d + 1).second)
        queue.push_back(n);
    }
  }
  return -1;
}

// Full knowledge: through caves without trap or wumpus (a wumpus on the gold would be shot).
int fullKnowledge(const World& w, const Spawn& s) {
  std::set<Cell> open{w.gold};
  for (int x = 0; x < w.size; ++x)
    for (int y = 0; y < w.size; ++y)
      if (!w.traps.count({x, y}) && !w.wumpi.count({x, y}))
        open.insert({x, y});
  return fewestTour(s, w.gold, open);
}

struct WorldCosts {
  int world = 0;
  std::string kind;
  bool gold = false, died = false;
  int actions = 0, turns = 0, moves = 0, shots = 0, grabs = 0, climbs = 0;
  int beforeGrab = 0, afterGrab = 0, homeFewest = -1;
  int revisits = 0;  // moves into a cave the agent had stood in before (before the grab)
  int brave = 0;     // moves into a cave the agent did not know to be safe
  int solves = 0;
  int abandoned = 0;   // solves that replaced a plan not yet finished (the agent learned something)
  int full = -1;       // fewest actions with full knowledge
  int hindsight = -1;  // fewest actions ladder -> gold -> ladder over the caves it visited
  std::map<std::string, int> byMode;
  double solveSeconds = 0;
  int uniqueCells = 0;
};

const std::vector<std::string> kModes{"gold", "home", "explore", "shoot", "brave", "leave", ""};

}  // namespace

int main(int argc, char** argv) {
  int size = 5, worlds = 100, agentsCount = 1;
  std::uint64_t seed = 1;
  std::string csv, worldsJson;
  int trace = -1;
  Placement placement = Placement::Thesis;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--size")
      size = std::atoi(argv[i + 1]);
    else if (a == "--worlds")
      worlds = std::atoi(argv[i + 1]);
    else if (a == "--seed")
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (a == "--csv")
      csv = argv[i + 1];
    else if (a == "--trace")
      trace = std::atoi(argv[i + 1]);
    else if (a == "--worlds-json")
      worldsJson = argv[i + 1];
    else if (a == "--agents")
      agentsCount = std::atoi(argv[i + 1]);
    else if (a == "--placement") {
      const auto p = placementFromString(argv[i + 1]);
      if (!p) {
        std::cerr << "wumpus_costs: --placement is 'thesis' or 'original', not '" << argv[i + 1]
                  << "'\n";
        return 2;
      }
      placement = *p;
    } else {
      std::cerr << "unknown option " << a << "\n";
      return 1;
    }
  }
  AspAgent agent(size);
  std::vector<WorldCosts> all;
  std::vector<double> solveTimes;
  std::ofstream json;
  if (!worldsJson.empty())
    json.open(worldsJson);
  for (int wi = 0; wi < worlds; ++wi) {
    const auto ew = experimentWorld(size, agentsCount, wi, seed, placement);
    World w = ew.world;
    w.spawns.resize(1);  // the first agent alone
    if (json) {
      auto cells = [](const std::set<Cell>& cs) {
        std::string t = "[";
        for (Cell c : cs)
          t += (t.size() > 1 ? "," : "") + std::string("[") + std::to_string(c.x) + "," +
               std::to_string(c.y) + "]";
        return t + "]";
      };
      json << "{\"world\":" << wi << ",\"size\":" << w.size << ",\"traps\":" << cells(w.traps)
           << ",\"wumpi\":" << cells(w.wumpi) << ",\"gold\":[" << w.gold.x << "," << w.gold.y
           << "],\"spawn\":[" << w.spawns[0].cell.x << "," << w.spawns[0].cell.y
           << "],\"heading\":\"" << aspName(w.spawns[0].heading) << "\"}\n";
    }
    Simulator sim(w);
    auto s = sim.spawn(w.spawns[0].agentId);
    agent.begin(*s, sim.perceive(s->id));
    sim.start();
    WorldCosts c;
    c.world = wi;
    c.kind = toString(classifySpawn(w, w.spawns[0]));
    std::string mode;
    std::set<Cell> visited{s->cell};
    std::vector<Cell> path{s->cell};
    std::size_t planLeft = 0;
    bool grabbed = false;
    while (auto who = sim.whoseTurn()) {
      const AgentState before = agent.state();
      const auto t0 = std::chrono::steady_clock::now();
      const Action act = agent.decide();
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const Decision& d = agent.lastDecision();
      if (d.solved) {
        ++c.solves;
        c.solveSeconds += dt;
        solveTimes.push_back(dt);
        if (planLeft > 0)
          ++c.abandoned;
        mode = d.mode;
      }
      planLeft = d.plan.size();
      if (wi == trace)
        std::fprintf(stderr, "%2d (%d,%d) %-5s %-10s %s%s\n", before.actions, before.cell.x,
                     before.cell.y, aspName(before.heading), toString(act), mode.c_str(),
                     d.solved ? " *" : "");
      ++c.byMode[mode];
      if (act == Action::Move) {
        const Cell ahead = step(before.cell, before.heading);
        if (inside(ahead, size)) {
          if (!d.safe.count(ahead))
            ++c.brave;
          if (!grabbed && visited.count(ahead))
            ++c.revisits;
        }
      }
      if (act == Action::Grab && !grabbed && before.cell == w.gold) {
        grabbed = true;
        c.homeFewest = fewestActions(before.cell, before.heading, w.spawns[0].cell, d.safe) + 1;
      }
      switch (act) {
        case Action::TurnLeft:
        case Action::TurnRight:
          ++c.turns;
          break;
        case Action::Move:
          ++c.moves;
          break;
        case Action::Shoot:
          ++c.shots;
          break;
        case Action::Grab:
          ++c.grabs;
          break;
        case Action::Climb:
          ++c.climbs;
          break;
      }
      if (grabbed && act != Action::Grab)
        ++c.afterGrab;
      else
        ++c.beforeGrab;
      const auto out = sim.act(*who, sim.turn(), act);
      agent.observe(out);
      if (out.agent.alive)
        visited.insert(out.agent.cell);
    }
    const AgentState& end = sim.agents()[0];
    c.gold = end.leftWithGold();
    c.died = !end.alive;
    c.actions = end.actions;
    c.full = fullKnowledge(w, w.spawns[0]);
    c.uniqueCells = int(visited.size());
    if (c.gold)
      c.hindsight = fewestTour(w.spawns[0], w.gold, visited);
    all.push_back(c);
  }

  std::ostream* out = &std::cout;
  std::ofstream file;
  if (!csv.empty()) {
    file.open(csv);
    out = &file;
  }
  *out << "world,kind,gold,died,actions,turns,moves,shots,grab,climb,before_grab,after_grab,"
          "home_fewest,revisits,brave_moves,solves,abandoned_plans,full_knowledge,hindsight,"
          "cells";
  for (const auto& m : kModes)
    *out << ",mode_" << (m.empty() ? "here" : m);
  *out << ",solve_ms\n";
  for (const auto& c : all) {
    *out << c.world << ',' << c.kind << ',' << c.gold << ',' << c.died << ',' << c.actions << ','
         << c.turns << ',' << c.moves << ',' << c.shots << ',' << c.grabs << ',' << c.climbs << ','
         << c.beforeGrab << ',' << c.afterGrab << ',' << c.homeFewest << ',' << c.revisits << ','
         << c.brave << ',' << c.solves << ',' << c.abandoned << ',' << c.full << ',' << c.hindsight
         << ',' << c.uniqueCells;
    for (const auto& m : kModes)
      *out << ',' << (c.byMode.count(m) ? c.byMode.at(m) : 0);
    *out << ',' << (c.solves ? 1000 * c.solveSeconds / c.solves : 0) << '\n';
  }
  // Summary over the solved worlds.
  int n = 0;
  std::map<std::string, double> sum;
  std::vector<double> actions;
  for (const auto& c : all) {
    if (!c.gold)
      continue;
    ++n;
    actions.push_back(c.actions);
    sum["actions"] += c.actions;
    sum["turns"] += c.turns;
    sum["moves"] += c.moves;
    sum["shots"] += c.shots;
    sum["before grab"] += c.beforeGrab;
    sum["after grab"] += c.afterGrab;
    sum["after grab, fewest known"] += c.homeFewest;
    sum["revisits before grab"] += c.revisits;
    sum["brave moves"] += c.brave;
    sum["solves"] += c.solves;
    sum["abandoned plans"] += c.abandoned;
    sum["full knowledge"] += c.full;
    sum["hindsight (visited caves)"] += c.hindsight;
    sum["caves visited"] += c.uniqueCells;
    for (const auto& m : kModes)
      sum["mode " + (m.empty() ? std::string("here") : m)] +=
          c.byMode.count(m) ? c.byMode.at(m) : 0;
  }
  double mean = 0, sd = 0;
  for (double a : actions)
    mean += a;
  mean /= std::max(1, n);
  for (double a : actions)
    sd += (a - mean) * (a - mean);
  sd = n > 1 ? std::sqrt(sd / (n - 1)) : 0;
  int died = 0, exhausted = 0;
  for (const auto& c : all) {
    died += c.died;
    exhausted += (!c.gold && !c.died);
  }
  double total = 0, worst = 0;
  for (double t : solveTimes) {
    total += t;
    worst = std::max(worst, t);
  }
  std::fprintf(stderr, "%d of %d worlds solved, %d died, %d left without gold\n", n, worlds, died,
               exhausted);
  std::fprintf(stderr, "actions on solved worlds: %.2f ± %.2f\n", mean, sd);
  for (const auto& [k, v] : sum)
    std::fprintf(stderr, "  %-28s %7.2f\n", k.c_str(), v / std::max(1, n));
  std::fprintf(stderr, "solves: %zu, mean %.2f ms, max %.2f ms, total %.1f s\n", solveTimes.size(),
               1000 * total / double(std::max<std::size_t>(1, solveTimes.size())), 1000 * worst,
               total);
  return 0;
}
