// knowteam wumpus ...: the extended Wumpus World (apps/wumpus; thesis §11.1, §12.1).
#include "WumpusCommands.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>

#include "Commands.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/wumpus/Experiment.hpp"
#include "knowteam/wumpus/Game.hpp"
#include "knowteam/wumpus/Replay.hpp"
#include "knowteam/wumpus/Solvability.hpp"
#include "knowteam/wumpus/WorldFile.hpp"
#include "knowteam/wumpus/WorldGenerator.hpp"

namespace knowteam::cli {

namespace {

using namespace knowteam::wumpus;

// "a,b,c" -> {"a", "b", "c"} (an empty text is one empty part).
std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos)
      end = text.size();
    parts.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

std::vector<int> parseIntList(const std::string& text, const char* option) {
  std::vector<int> out;
  for (const auto& part : splitCommas(text)) {
    const auto dash = part.find('-');
    try {
      if (dash != std::string::npos && dash > 0) {
        const int a = std::stoi(part.substr(0, dash)), b = std::stoi(part.substr(dash + 1));
        if (a > b)
          throw std::invalid_argument("range");
        for (int i = a; i <= b; ++i)
          out.push_back(i);
      } else {
        out.push_back(std::stoi(part));
      }
    } catch (const std::exception&) {
      throw InputError(
          fmt::format("{} '{}': expected numbers and ranges like 1-5,7", option, text));
    }
  }
  return out;
}

std::vector<bool> parseSharing(const std::string& text) {
  std::vector<bool> out;
  for (const auto& part : splitCommas(text)) {
    if (part == "off")
      out.push_back(false);
    else if (part == "on")
      out.push_back(true);
    else
      throw InputError("--sharing '" + text + "': expected on, off or on,off");
  }
  return out;
}

void printWorld(const World& w, const Simulator* sim = nullptr) {
  for (int y = w.size - 1; y >= 0; --y) {
    std::string line;
    for (int x = 0; x < w.size; ++x) {
      const Cell c{x, y};
      std::string tile;
      if (w.traps.count(c))
        tile += 'T';
      if ((sim ? sim->livingWumpi() : w.wumpi).count(c))
        tile += 'W';
      if (w.gold == c)
        tile += 'G';
      for (const auto& s : w.spawns)
        if (s.cell == c)
          tile += std::to_string(s.agentId);
      if (tile.empty())
        tile = ".";
      line += fmt::format("{:<5}", tile);
    }
    std::cout << fmt::format("{:>2} {}\n", y, line);
  }
  std::string axis = "   ";
  for (int x = 0; x < w.size; ++x)
    axis += fmt::format("{:<5}", x);
  std::cout << axis << "\n(T trap, W wumpus, G gold, digits: the ladder of that agent)\n";
}

void runClassify(const std::string& file) {
  const World w = loadWorldFile(file);
  const auto c = classify(w);
  printWorld(w);
  std::cout << "world: " << toString(c.world) << "\n";
  for (std::size_t i = 0; i < w.spawns.size(); ++i) {
    std::cout << fmt::format("agent {} at {} facing {}: {}\n", w.spawns[i].agentId,
                             toString(w.spawns[i].cell), toString(w.spawns[i].heading),
                             toString(c.spawns[i]));
  }
}

struct PlayOptions {
  std::string file;
  bool sharing = false;
  bool quiet = false;
  std::string record;
  int maxActions = 0;
};

void runPlay(const PlayOptions& o) {
  const World w = loadWorldFile(o.file);
  GameOptions g;
  g.sharing = o.sharing;
  g.maxActionsPerAgent = o.maxActions;
  const auto r = playGame(w, g);
  if (!o.quiet) {
    printWorld(w);
    for (const auto& t : r.history) {
      std::cout << fmt::format("turn {:>3} agent {} {:<9} -> {} {:<5} {}{}{}\n", t.turn, t.agentId,
                               toString(t.action), toString(t.agent.cell),
                               toString(t.agent.heading), toString(t.perceptions),
                               t.agent.alive ? "" : " DIED", t.agent.exited ? " LEFT" : "");
    }
  }
  for (const auto& a : r.agents) {
    std::cout << fmt::format("agent {}: {} after {} actions\n", a.id,
                             a.leftWithGold ? "left with gold"
                             : a.died       ? "died"
                             : a.exited     ? "left without gold"
                                            : "gave up",
                             a.actions);
  }
  std::cout << fmt::format("{}: {} of {} agents left with gold, {} Inform acts, {:.2f} s\n",
                           r.solved ? "solved" : "not solved", r.leftWithGold(), r.agents.size(),
                           r.informs, r.seconds);
  if (!o.record.empty()) {
    writeReplay(w, r, o.record);
    std::cout << "recorded the run in " << o.record << "\n";
  }
}

struct ExperimentCli {
  std::string sizes = "5,6";
  std::string agents = "1-5";
  int worlds = 100;
  std::string sharing = "off,on";
  std::uint64_t seed = 1;
  int threads = 2;
  std::string out = "wumpus-experiment";
  std::string placement = "thesis";
  bool handy = false;
};

// --placement of `generate` and `experiment`: where the gold and the ladders may be drawn.
constexpr const char* kPlacementHelp =
    "Where gold and ladders may lie: 'thesis' (§12.1: a ladder on no trap, wumpus, gold or "
    "ladder) or 'original' (as the thesis's simulator: also no breeze or stench at a ladder, "
    "the gold on no wumpus)";

Placement placementOption(const std::string& text) {
  if (auto p = placementFromString(text))
    return *p;
  throw InputError(fmt::format("--placement: '{}' is neither 'thesis' nor 'original'", text));
}

void runExperimentCommand(const ExperimentCli& c) {
  ExperimentOptions o;
  o.sizes = parseIntList(c.sizes, "--sizes");
  o.agents = parseIntList(c.agents, "--agents");
  for (int s : o.sizes)
    if (s < 3 || s > 12)
      throw InputError(fmt::format("--sizes: {} is not between 3 and 12", s));
  for (int a : o.agents)
    if (a < 1 || a > 10)
      throw InputError(fmt::format("--agents: {} is not between 1 and 10", a));
  o.worlds = c.worlds;
  o.sharing = parseSharing(c.sharing);
  o.seed = c.seed;
  o.placement = placementOption(c.placement);
  o.threads = c.threads;
  if (c.handy)
    o.clingoArgs = {"--configuration=handy"};
  const auto started = std::chrono::steady_clock::now();
  std::mutex printing;
  o.progress = [&](std::size_t done, std::size_t total) {
    std::lock_guard lock(printing);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const int width = 40, filled = int(width * done / total);
    const double eta = done ? elapsed / double(done) * double(total - done) : 0;
    std::cerr << fmt::format("\r[{}{}] {}/{} runs  {:.0f} s elapsed, about {:.0f} s left ",
                             std::string(filled, '#'), std::string(width - filled, '.'), done,
                             total, elapsed, eta)
              << std::flush;
  };
  const auto rows = runExperiment(o);
  std::cerr << "\n";
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::filesystem::create_directories(c.out);
  const auto csv = std::filesystem::path(c.out) / "runs.csv";
  writeCsv(rows, csv);
  const auto summary = summarise(rows);
  const auto plots = writePlots(summary, c.out);
  std::ofstream(std::filesystem::path(c.out) / "summary.md") << summaryTable(summary);
  std::cout << summaryTable(summary);
  std::cout << fmt::format(
      "{} runs in {:.1f} s on {} threads (placement {})\nCSV: {}\nsummary: {}\n", rows.size(),
      seconds, o.threads, toString(o.placement), csv.string(),
      (std::filesystem::path(c.out) / "summary.md").string());
  for (const auto& p : plots)
    std::cout << "plot: " << p.string() << "\n";
}

}  // namespace

void addWumpusCommands(CLI::App& app) {
  auto* wumpus =
      app.add_subcommand("wumpus", "The extended multi-agent Wumpus World (thesis §11.1, §12.1)");
  wumpus->require_subcommand(1);

  auto gen = std::make_shared<GeneratorOptions>();
  auto genSeed = std::make_shared<std::uint64_t>(1);
  auto genOut = std::make_shared<std::string>();
  auto genPlacement = std::make_shared<std::string>("thesis");
  auto* generate = wumpus->add_subcommand(
      "generate", "Generate a random world (constraints 1-7 of §11.1.2) as .wwf");
  generate->add_option("--size", gen->size, "Width and height")->capture_default_str();
  generate->add_option("--traps", gen->traps, "Number of traps")->capture_default_str();
  generate->add_option("--wumpi", gen->wumpi, "Number of wumpi")->capture_default_str();
  generate->add_option("--agents", gen->agents, "Number of agents (ladders)")
      ->capture_default_str();
  generate->add_option("--seed", *genSeed, "Random seed: the same seed gives the same world")
      ->capture_default_str();
  generate->add_flag("!--no-arrow", gen->agentHasArrow, "Agents start without an arrow");
  generate->add_option("--placement", *genPlacement, kPlacementHelp)->capture_default_str();
  generate->add_option("-o,--output", *genOut, "Write the world here (default: print it)");
  generate->callback([gen, genSeed, genOut, genPlacement] {
    gen->placement = placementOption(*genPlacement);
    const World w = generateWorld(*gen, *genSeed);
    if (genOut->empty()) {
      std::cout << worldFileText(w);
    } else {
      saveWorldFile(w, *genOut);
      printWorld(w);
      std::cout << "world: " << toString(classify(w).world) << "\nwrote " << *genOut << "\n";
    }
  });

  auto classifyFile = std::make_shared<std::string>();
  auto* classifyCmd = wumpus->add_subcommand(
      "classify", "Classify a world and its ladders: solvable, brave, unsolvable");
  classifyCmd->add_option("world", *classifyFile, "A .wwf world file")->required();
  classifyCmd->callback([classifyFile] { runClassify(*classifyFile); });

  auto play = std::make_shared<PlayOptions>();
  auto* playCmd =
      wumpus->add_subcommand("play", "Let ASP agents play a world in this process, turn by turn");
  playCmd->add_option("world", play->file, "A .wwf world file")->required();
  playCmd->add_flag("--sharing", play->sharing,
                    "Agents Inform each other of perceptions and deaths");
  playCmd->add_flag("-q,--quiet", play->quiet, "Print only the outcome");
  playCmd->add_option("--record", play->record, "Write the run as JSON for 'knowteam wumpus view'");
  playCmd->add_option("--max-actions", play->maxActions,
                      "Actions per agent before it is taken out (0: 10*size^2)");
  playCmd->callback([play] { runPlay(*play); });

  auto exp = std::make_shared<ExperimentCli>();
  auto* expCmd = wumpus->add_subcommand("experiment",
                                        "The thesis's experiment (§12.1): CSV, summary and plots");
  expCmd->add_option("--sizes", exp->sizes, "World sizes, e.g. 5,6")->capture_default_str();
  expCmd->add_option("--agents", exp->agents, "Agent counts, e.g. 1-5")->capture_default_str();
  expCmd->add_option("--worlds", exp->worlds, "Worlds per size and agent count")
      ->capture_default_str();
  expCmd->add_option("--sharing", exp->sharing, "off, on, or off,on")->capture_default_str();
  expCmd->add_option("--seed", exp->seed, "Seed of all worlds")->capture_default_str();
  expCmd->add_option("--placement", exp->placement, kPlacementHelp)->capture_default_str();
  expCmd->add_option("--threads", exp->threads, "Runs in parallel")->capture_default_str();
  expCmd->add_option("-o,--out", exp->out, "Directory for runs.csv, summary.md and the plots")
      ->capture_default_str();
  expCmd->add_flag("--handy", exp->handy,
                   "clingo's 'handy' configuration, as in the thesis (slower here)");
  expCmd->callback([exp] { runExperimentCommand(*exp); });

  addWumpusNetCommands(*wumpus);
}

}  // namespace knowteam::cli
