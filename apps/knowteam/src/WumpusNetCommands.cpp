// knowteam wumpus serve | agent | view.
#include <httplib.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "WumpusCommands.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/core/Logger.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/wumpus/Replay.hpp"
#include "knowteam/wumpus/WorldFile.hpp"
#include "knowteam/wumpus/WumpusClient.hpp"
#include "knowteam/wumpus/WumpusServer.hpp"

namespace knowteam::cli {

namespace {

void runView(const std::string& file, int port, const std::string& host) {
  std::ifstream in(file);
  if (!in)
    throw InputError("cannot open the replay", Location(file));
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string replay = buffer.str();
  httplib::Server server;
  server.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(wumpus::replayViewerHtml(), "text/html; charset=utf-8");
  });
  server.Get("/replay.json", [&replay](const httplib::Request&, httplib::Response& res) {
    res.set_content(replay, "application/json");
  });
  std::cout << "view the run at http://" << host << ":" << port << "/ (Ctrl-C to stop)"
            << std::endl;
  if (!server.listen(host, port))
    throw SystemError("cannot listen on " + host + ":" + std::to_string(port));
}

struct ServeOptions {
  std::string file;
  std::string publish = "tcp://127.0.0.1:5701";
  std::string requests = "tcp://127.0.0.1:5702";
  std::size_t agents = 0;
  double timeout = 600;
  std::string record;
};

void runServe(const ServeOptions& o) {
  const wumpus::World world = wumpus::loadWorldFile(o.file);
  net::Context context;
  wumpus::ServerOptions so;
  so.publishAddress = o.publish;
  so.requestAddress = o.requests;
  so.expectedAgents = o.agents;
  so.log = Logger("wumpus-simulator", std::make_shared<StreamSink>(), LogLevel::Info);
  wumpus::WumpusServer server(context, world, so);
  std::cout << "simulator: agents hear it at " << server.publishEndpoint() << " and talk to it at "
            << server.requestEndpoint() << "; waiting for "
            << (o.agents ? o.agents : world.spawns.size()) << " agents" << std::endl;
  const bool over =
      server.runUntilOver(std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<long>(o.timeout * 1000)));
  wumpus::GameResult result;
  for (const auto& a : server.simulator().agents()) {
    result.agents.push_back({a.id, a.leftWithGold(), a.exited, !a.alive, a.actions});
    std::cout << "agent " << a.id << ": "
              << (a.leftWithGold() ? "left with gold"
                  : !a.alive       ? "died"
                  : a.exited       ? "left without gold"
                                   : "still inside")
              << " after " << a.actions << " actions\n";
  }
  result.history = server.simulator().history();
  result.informs = server.informsRelayed();
  result.solved = result.leftWithGold() > 0;
  std::cout << server.simulator().history().size() << " turns, " << server.refused()
            << " actions refused, " << server.informsRelayed() << " Informs relayed\n";
  if (!o.record.empty())
    wumpus::writeReplay(world, result, o.record);
  if (!over)
    throw StateError("the game was not over after " + std::to_string(o.timeout) + " s");
}

struct AgentCli {
  int id = 1;
  std::string server = "tcp://127.0.0.1:5701";
  std::string requests = "tcp://127.0.0.1:5702";
  bool sharing = false;
  int agents = 1;
  double timeout = 60;
};

void runAgent(const AgentCli& c) {
  net::Context context;
  wumpus::ClientOptions o;
  o.serverPublish = c.server;
  o.serverRequest = c.requests;
  o.agentId = c.id;
  o.sharing = c.sharing;
  for (int i = 1; i <= c.agents; ++i)
    o.teammates.push_back(i);
  o.timeout = std::chrono::milliseconds(static_cast<long>(c.timeout * 1000));
  o.agent.log = Logger("wumpus-agent-" + std::to_string(c.id), std::make_shared<StreamSink>(),
                       LogLevel::Warn);
  const auto r = wumpus::WumpusClient(context, o).play();
  std::cout << "agent " << r.id << ": "
            << (r.leftWithGold ? "left with gold"
                : r.died       ? "died"
                : r.exited     ? "left without gold"
                               : "gave up")
            << " after " << r.actions << " actions\n";
}

}  // namespace

void addWumpusNetCommands(CLI::App& wumpus) {
  auto file = std::make_shared<std::string>();
  auto port = std::make_shared<int>(8090);
  auto host = std::make_shared<std::string>("127.0.0.1");
  auto* view = wumpus.add_subcommand(
      "view", "Serve a page that steps through a recorded run (play --record)");
  view->add_option("replay", *file, "A replay written by 'knowteam wumpus play --record'")
      ->required();
  view->add_option("--port", *port, "HTTP port")->capture_default_str();
  view->add_option("--host", *host, "Address to listen on")->capture_default_str();
  view->callback([file, port, host] { runView(*file, *port, *host); });

  auto serve = std::make_shared<ServeOptions>();
  auto* serveCmd = wumpus.add_subcommand(
      "serve", "Run the simulator for agents over the middleware, strictly in turns");
  serveCmd->add_option("world", serve->file, "A .wwf world file")->required();
  serveCmd->add_option("--publish", serve->publish, "Where agents hear the simulator")
      ->capture_default_str();
  serveCmd->add_option("--requests", serve->requests, "Where agents talk to the simulator")
      ->capture_default_str();
  serveCmd->add_option("--agents", serve->agents, "Start when this many spawned (0: every ladder)")
      ->capture_default_str();
  serveCmd->add_option("--timeout", serve->timeout, "Seconds before giving up")
      ->capture_default_str();
  serveCmd->add_option("--record", serve->record,
                       "Write the run as JSON for 'knowteam wumpus view'");
  serveCmd->callback([serve] { runServe(*serve); });

  auto agent = std::make_shared<AgentCli>();
  auto* agentCmd =
      wumpus.add_subcommand("agent", "One ASP agent that plays against 'knowteam wumpus serve'");
  agentCmd->add_option("--id", agent->id, "Agent id (its ladder's startAgentID)")
      ->capture_default_str();
  agentCmd->add_option("--server", agent->server, "The simulator's publish address")
      ->capture_default_str();
  agentCmd->add_option("--requests", agent->requests, "The simulator's request address")
      ->capture_default_str();
  agentCmd->add_flag("--sharing", agent->sharing, "Inform teammates and use what they tell");
  agentCmd->add_option("--agents", agent->agents, "Team size: teammates are ids 1..N")
      ->capture_default_str();
  agentCmd->add_option("--timeout", agent->timeout, "Seconds of silence before giving up")
      ->capture_default_str();
  agentCmd->callback([agent] { runAgent(*agent); });
}

}  // namespace knowteam::cli
