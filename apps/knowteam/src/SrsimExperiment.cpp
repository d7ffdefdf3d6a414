// knowteam srsim experiment: the four knowledge configurations of thesis §12.2 on the service-robot
// simulator, in process and faster than real time; knowteam srsim agent: one robot agent live
// over the middleware (apps/servicerobots/agent).
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "Commands.hpp"
#include "knowteam/commonsense/ConceptStore.hpp"
#include "knowteam/commonsense/DumpImporter.hpp"
#include "knowteam/commonsense/WordNetImporter.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/core/SystemClock.hpp"
#include "knowteam/dialogue/IdentityFile.hpp"
#include "knowteam/engine/model/Model.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/servicerobots/ObjectsFile.hpp"
#include "knowteam/servicerobots/TmxLoader.hpp"
#include "knowteam/servicerobots/agent/Experiment.hpp"
#include "knowteam/servicerobots/agent/LiveRobot.hpp"
#include "knowteam/servicerobots/agent/RobotAgent.hpp"
#include "knowteam/servicerobots/agent/RobotSpeechActs.hpp"
#include "knowteam/servicerobots/agent/SummaryPlot.hpp"

namespace knowteam::cli {

namespace {

using namespace knowteam::servicerobots::agent;

struct ExperimentCliOptions {
  std::string configs = "sensors,commonsense,human,shared";
  std::size_t tasks = 100;
  std::uint64_t seed = 1;
  int robots = 3;
  std::string map = "../shared/maps/department/Department.tmx";
  std::string objects;
  std::string conceptnet;  // a store; empty: built from the dump and WordNet below
  std::string dump = "../shared/conceptnet/household.csv";
  std::string wordnet = "/usr/share/wordnet";
  std::string lesson = kDefaultLesson;
  std::string csv = "srsim-experiment.csv";
  std::string svg;  // empty: no plot
  bool quiet = false;
};

// Thesis §12.2, Figure 12.8: seconds per task, mean and sd over 3000 tasks.
std::pair<double, double> thesisFigure(KnowledgeConfig c) {
  switch (c) {
    case KnowledgeConfig::Sensors:
      return {10.03, 8.52};
    case KnowledgeConfig::Commonsense:
      return {10.98, 9.34};
    case KnowledgeConfig::Human:
      return {8.08, 5.5};
    case KnowledgeConfig::Shared:
      return {7.11, 4.25};
  }
  return {0, 0};
}

std::vector<KnowledgeConfig> parseConfigs(const std::string& text) {
  std::vector<KnowledgeConfig> out;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    const auto c = parseKnowledgeConfig(part);
    if (!c)
      throw InputError("--config '" + part +
                       "': expected sensors, commonsense, human, shared or all");
    out.push_back(*c);
  }
  if (out.empty())
    throw InputError("--config: no configuration given");
  return out;
}

std::vector<CommonsenseLocation> commonsenseFor(const ExperimentCliOptions& o,
                                                const std::filesystem::path& csv) {
  std::filesystem::path file = o.conceptnet;
  if (file.empty()) {
    // A small store of our own, built once beside the CSV: the household edges and WordNet
    // (for "kitchen IsA room").
    file = std::filesystem::absolute(csv).parent_path() / "srsim-conceptnet.sqlite";
    if (!std::filesystem::exists(file)) {
      const auto partial = std::filesystem::path(file.string() + ".part");
      std::filesystem::remove(partial);
      {
        commonsense::ConceptStore store(partial);
        commonsense::importDump(store, o.dump);
        commonsense::importWordNet(store, o.wordnet);
      }
      std::filesystem::rename(partial, file);
    }
  }
  commonsense::ConceptStore store(file, commonsense::ConceptStore::Mode::ReadOnly);
  return typicalCupLocations(store);
}

void runExperimentCommand(const ExperimentCliOptions& o) {
  const auto configs = parseConfigs(o.configs);
  if (o.tasks == 0)
    throw InputError("--tasks must be at least 1");
  // The CSV's folder (where the default ConceptNet store is built too) is made if missing.
  std::filesystem::create_directories(std::filesystem::absolute(o.csv).parent_path());
  const auto plans = loadTransportPlans();
  std::vector<CommonsenseLocation> commonsense;
  for (auto c : configs)
    if (usesCommonsense(c) && commonsense.empty())
      commonsense = commonsenseFor(o, o.csv);
  if (!o.quiet && !commonsense.empty()) {
    std::cout << "ConceptNet (Algorithm 2, cup in room):";
    for (const auto& l : commonsense)
      std::cout << " " << l.name << " (" << fmt::format("{:.2f}", l.weight) << ")";
    std::cout << "\n";
  }
  std::ofstream csv(o.csv);
  if (!csv)
    throw InputError("cannot write " + o.csv);
  std::vector<TaskRecord> all;
  std::vector<std::pair<ExperimentResult, KnowledgeConfig>> results;
  for (auto c : configs) {
    ExperimentOptions eo;
    eo.config = c;
    eo.tasks = o.tasks;
    eo.seed = o.seed;
    eo.robots = o.robots;
    eo.map = o.map;
    eo.objects = o.objects;
    eo.commonsense = commonsense;
    eo.lesson = o.lesson;
    const std::size_t step = std::max<std::size_t>(1, o.tasks / 10);
    auto r = runExperiment(eo, *plans, [&](std::size_t done) {
      if (!o.quiet && done % step == 0)
        std::cerr << toString(c) << ": " << done << "/" << o.tasks << " tasks\n";
    });
    all.insert(all.end(), r.tasks.begin(), r.tasks.end());
    results.emplace_back(std::move(r), c);
  }
  writeCsv(csv, all);
  std::cout << fmt::format("{:<12} {:>6} {:>9} {:>8} {:>16} {:>9} {:>12}\n", "config", "tasks",
                           "mean s", "sd s", "thesis mean±sd", "wall s", "wall ms/task");
  for (const auto& [r, c] : results) {
    const auto s = summarise(r.tasks);
    const auto [tm, tsd] = thesisFigure(c);
    std::cout << fmt::format("{:<12} {:>6} {:>9.2f} {:>8.2f} {:>16} {:>9.2f} {:>12.2f}{}\n",
                             toString(c), s.count, s.mean, s.sd,
                             fmt::format("{:.2f} ± {:.2f}", tm, tsd), r.wallSeconds,
                             s.count ? 1000.0 * r.wallSeconds / static_cast<double>(s.count) : 0.0,
                             r.hitTickLimit ? "  (stopped at the tick limit)" : "");
  }
  std::cout << "per task: " << o.csv << "\n";
  if (!o.svg.empty()) {
    std::vector<SummaryBar> bars;
    for (const auto& [r, c] : results) {
      const auto s = summarise(r.tasks);
      const auto [tm, tsd] = thesisFigure(c);
      bars.push_back({toString(c), s.mean, s.sd, tm, tsd});
    }
    std::ofstream svg(o.svg);
    if (!svg)
      throw InputError("cannot write " + o.svg);
    writeSummarySvg(svg, bars);
    std::cout << "plot: " << o.svg << "\n";
  }
}

struct AgentCliOptions {
  std::string map;
  int id = 1;
  std::string config = "all";
  std::string connect = "tcp://127.0.0.1:5801";
  std::string commands = "tcp://127.0.0.1:5802";
  std::string identity;                // NAME.id; empty: a fresh one named robot<id>
  std::vector<std::string> humans;     // NAME.pub of humans who may teach and command it
  std::vector<std::string> teammates;  // NAME.pub of teammates
  std::string inbox = "tcp://127.0.0.1:*";
  std::string outbox = "tcp://127.0.0.1:*";
  std::vector<std::string> teammateInboxes, teammateOutboxes;
  std::string monitor = "tcp://127.0.0.1:*";
  std::string conceptnet;
  std::vector<int> spawn;  // X Y
  double seconds = 600;
};

void runAgentCommand(const AgentCliOptions& o) {
  const auto config = parseKnowledgeConfig(o.config);
  if (!config)
    throw InputError("--config '" + o.config +
                     "': expected sensors, commonsense, human, shared or all");
  if (o.seconds <= 0)
    throw InputError("--seconds must be positive");
  if (!o.spawn.empty() && o.spawn.size() != 2)
    throw InputError("--spawn takes X Y");
  // The plans are compiled in; the map is the simulator's (walls, rooms, doors).
  const auto plans = loadTransportPlans();
  const servicerobots::GridMap map = servicerobots::loadTmxMap(o.map);
  dialogue::Identity self;
  if (o.identity.empty()) {
    self = dialogue::Identity::generate("robot" + std::to_string(o.id));
    self.id = robotAgentId(o.id);  // as in the experiment
  } else {
    self = dialogue::loadIdentity(o.identity);
  }
  dialogue::Directory peers;
  LiveRobotOptions lo;
  lo.robot.robotId = o.id;
  lo.robot.config = *config;
  lo.robot.teachers.clear();
  for (const auto& f : o.humans) {
    const auto peer = dialogue::loadPeer(f, dialogue::PeerRole::Human);
    lo.robot.teacherIds.push_back(peer.id);
    peers.add(peer);
  }
  for (const auto& f : o.teammates) {
    const auto peer = dialogue::loadPeer(f, dialogue::PeerRole::Teammate);
    lo.robot.teammateIds.push_back(peer.id);
    peers.add(peer);
  }
  if (usesCommonsense(*config) && !o.conceptnet.empty()) {
    commonsense::ConceptStore store(o.conceptnet, commonsense::ConceptStore::Mode::ReadOnly);
    lo.robot.commonsense = typicalCupLocations(store);
  }
  lo.simulator = o.connect;
  lo.commands = o.commands;
  if (!o.spawn.empty())
    lo.spawnAt = servicerobots::Cell{o.spawn[0], o.spawn[1]};
  lo.dialogue.inbox = o.inbox;
  lo.dialogue.outbox = o.outbox;
  lo.dialogue.peerInboxes = o.teammateInboxes;
  lo.dialogue.peerOutboxes = o.teammateOutboxes;
  lo.monitor = o.monitor;
  net::Context context;
  SystemClock clock;
  LiveRobot robot(context, map, *plans, clock, self, peers, lo);
  std::cout << "robot " << o.id << " (" << self.name << ", id " << self.id.toString() << ", key "
            << self.keys.publicKey << "), " << toString(*config) << ": speech acts to inbox "
            << robot.dialogue().inboxEndpoint() << ", replies from outbox "
            << robot.dialogue().outboxEndpoint();
  if (!robot.monitorEndpoint().empty())
    std::cout << "; monitor (studio --connect) " << robot.monitorEndpoint();
  std::cout << std::endl;
  const TimePoint end = clock.now() + fromSeconds(o.seconds);
  std::uint64_t completed = 0;
  while (clock.now() < end) {
    robot.poll(std::chrono::milliseconds(5));
    if (robot.tasksCompleted() != completed) {
      completed = robot.tasksCompleted();
      std::cout << "completed task " << completed << std::endl;
    }
  }
  std::cout << robot.tasksCompleted() << " tasks completed, " << robot.actionsSent() << " actions, "
            << robot.robot().teachingErrors() << " acts refused\n";
}

}  // namespace

void addSrsimExperimentCommand(CLI::App& srsim) {
  auto a = std::make_shared<AgentCliOptions>();
  auto* ag = srsim.add_subcommand(
      "agent",
      "One robot agent live on a running simulator (srsim serve or studio --srsim-run): "
      "speech acts over the middleware (knowteam teach), its engine for the Studio's monitor");
  ag->add_option("map", a->map, "The simulator's Tiled map (.tmx)")->required();
  ag->add_option("--id", a->id, "Robot id");
  ag->add_option("--config", a->config, "sensors, commonsense, human, shared or all");
  ag->add_option("--connect", a->connect, "The simulator's publish address");
  ag->add_option("--commands", a->commands, "The simulator's command address");
  ag->add_option("--identity", a->identity, "Its identity (NAME.id); default: a fresh robot<id>");
  ag->add_option("--human", a->humans, "A human who may teach and command it (NAME.pub)");
  ag->add_option("--teammate", a->teammates, "A teammate (NAME.pub)");
  ag->add_option("--inbox", a->inbox, "Where speech acts reach it (bound)");
  ag->add_option("--outbox", a->outbox, "Where its replies and Informs go out (bound)");
  ag->add_option("--teammate-inbox", a->teammateInboxes, "A teammate's inbox");
  ag->add_option("--teammate-outbox", a->teammateOutboxes, "A teammate's outbox");
  ag->add_option("--monitor", a->monitor, "Where its engine publishes for the Studio ('' none)");
  ag->add_option("--conceptnet", a->conceptnet, "ConceptNet store (configurations with it)");
  ag->add_option("--spawn", a->spawn, "Spawn cell X Y (default: a random free cell)")->expected(2);
  ag->add_option("--seconds", a->seconds, "How long to run (wall clock)");
  ag->callback([a] { runAgentCommand(*a); });

  auto o = std::make_shared<ExperimentCliOptions>();
  auto* e = srsim.add_subcommand(
      "experiment",
      "The four knowledge configurations of thesis §12.2: robots serving transport tasks, in "
      "process, faster than real time; CSV per task and a summary next to the thesis's figures");
  e->add_option("--config", o->configs,
                "sensors, commonsense, human, shared (= all), or several separated by commas");
  e->add_option("--tasks", o->tasks, "Completed tasks per configuration");
  e->add_option("--seed", o->seed, "Seed of the simulator (the same for every configuration)");
  e->add_option("--robots", o->robots, "Number of robots");
  e->add_option("--map", o->map, "Tiled map (.tmx)");
  e->add_option("--objects", o->objects, "Objects file (default: Objects.conf beside the map)");
  e->add_option("--conceptnet", o->conceptnet,
                "ConceptNet store (default: built beside the CSV from --dump and WordNet)");
  e->add_option("--dump", o->dump, "ConceptNet edges for the default store");
  e->add_option("--wordnet", o->wordnet, "WordNet database directory for the default store");
  e->add_option("--lesson", o->lesson, "ASP the department's people teach (human, shared)");
  e->add_option("--csv", o->csv, "Where the per-task CSV goes");
  e->add_option("--svg", o->svg, "Where a bar chart beside thesis Figure 12.8 goes (SVG)");
  e->add_flag("--quiet", o->quiet, "No progress");
  e->callback([o] { runExperimentCommand(*o); });
}

}  // namespace knowteam::cli
