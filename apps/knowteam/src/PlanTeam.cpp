// knowteam plan team: one engine of a team on real time, talking to its teammates over the
// middleware (NetworkTeamChannel); prints its rule applications and, at the end, where it is.
#include "PlanTeam.hpp"

#include <iostream>
#include <mutex>

#include "PlanRun.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/core/SystemClock.hpp"
#include "knowteam/engine/runtime/Engine.hpp"
#include "knowteam/net/NetworkTeamChannel.hpp"

namespace knowteam::cli {

namespace {

void collectTasks(const engine::NodeSnapshot& node, nlohmann::json& tasks) {
  if (!node.behaviour) {
    tasks[node.name] = node.task;
  }
  for (const auto& c : node.children) {
    collectTasks(c, tasks);
  }
}

void runTeam(const TeamOptions& o) {
  if (o.agent == 0) {
    throw InputError("--agent-id must be a positive number");
  }
  if (o.frequency <= 0 || o.seconds <= 0) {
    throw InputError("--frequency and --seconds must be positive");
  }
  if (o.bind.empty() && o.groups.empty()) {
    throw InputError("give --bind (where teammates reach this agent) or --group (multicast)");
  }
  const auto model = loadPlansOrThrow(o.dirs);
  const auto registry = registryWithBindings(o.bindings);
  engine::EngineOptions options;
  options.masterPlan = o.master;
  options.agent = AgentId(o.agent);
  options.agentName = o.name.empty() ? "agent-" + std::to_string(o.agent) : o.name;
  options.role = o.role;
  for (const auto& c : o.capabilities) {
    options.capabilities.insert(splitPair(c, "--capability"));
  }
  net::Context context;
  net::NetworkTeamChannelOptions channelOptions;
  channelOptions.name = options.agentName;
  channelOptions.bind = o.bind;
  channelOptions.peers = o.peers;
  channelOptions.groups = o.groups;
  net::NetworkTeamChannel channel(context, channelOptions);
  SystemClock clock;
  engine::EngineSeams seams;
  seams.teamChannel = &channel;
  engine::Engine engine(*model, registry, clock, options, Logger{}, seams);
  std::mutex out;
  engine.ruleLog().setListener([&](const engine::RuleApplication& a) {
    std::lock_guard lock(out);
    std::cout << (o.json ? a.toJson().dump() : a.toString()) << std::endl;
  });
  engine.start(o.frequency);
  clock.sleepFor(std::chrono::duration_cast<Duration>(std::chrono::duration<double>(o.seconds)));
  engine.stop();
  const auto snapshot = engine.snapshot();
  nlohmann::json tasks = nlohmann::json::object();
  if (snapshot.root) {
    collectTasks(*snapshot.root, tasks);
  }
  nlohmann::json team = nlohmann::json::array();
  for (const auto a : engine.team()) {
    team.push_back(a.value());
  }
  std::lock_guard lock(out);
  const nlohmann::json summary = {
      {"agent", o.agent}, {"team", team}, {"tasks", tasks}, {"role", snapshot.role}};
  std::cout << (o.json ? summary.dump() : "summary: " + summary.dump()) << std::endl;
}

}  // namespace

void addPlanTeamCommand(CLI::App& plan, TeamOptions& options) {
  auto* team = plan.add_subcommand(
      "team", "Run one engine of a team on real time, over the middleware, for a while");
  team->add_option("dirs", options.dirs, "Plan directories or files")->required();
  team->add_option("--master", options.master, "Name of the top-level plan")->required();
  team->add_option("--agent-id", options.agent, "This agent's id (a positive number)")->required();
  team->add_option("--name", options.name, "This agent's name");
  team->add_option("--bind", options.bind, "Address this agent publishes on (tcp://, ipc://)");
  team->add_option("--peer", options.peers, "A teammate's publishing address");
  team->add_option("--group", options.groups, "A multicast group (epgm://, norm://)");
  team->add_option("--capability", options.capabilities, "KEY=VALUE for role allocation");
  team->add_option("--bind-impl", options.bindings,
                   "NAME=GENERIC: run the model's behaviour or condition NAME generically");
  team->add_option("--role", options.role, "A fixed role (default: from capabilities)");
  team->add_option("--frequency", options.frequency, "Iterations per second")
      ->capture_default_str();
  team->add_option("--seconds", options.seconds, "How long to run")->capture_default_str();
  team->add_flag("--json", options.json, "Rule applications and the summary as JSON lines");
  team->callback([&options] { runTeam(options); });
}

}  // namespace knowteam::cli
