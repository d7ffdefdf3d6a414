#include "knowteam/studio/StudioServer.hpp"

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <mutex>
#include <optional>

#include "knowteam/commonsense/AspTranslator.hpp"
#include "knowteam/commonsense/ConceptStore.hpp"
#include "knowteam/commonsense/EdgeQuery.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"
#include "knowteam/studio/AgentKbConsole.hpp"
#include "knowteam/studio/CodeGenerator.hpp"
#include "knowteam/studio/EmbeddedSimulator.hpp"
#include "knowteam/studio/JsonIds.hpp"
#include "knowteam/studio/LiveMonitor.hpp"
#include "knowteam/studio/PlanFolder.hpp"
#include "knowteam/studio/ServiceRobotView.hpp"
#include "knowteam/studio/WumpusView.hpp"

namespace knowteam::studio {

namespace fs = std::filesystem;
using nlohmann::json;

struct StudioServer::State {
  StudioOptions options;
  KbBackendFactory kbFactory;
  PlanFolder folder;
  std::unique_ptr<KbConsole> console;
  LiveMonitor monitor;
  std::optional<EmbeddedSimulator> embedded;  // --srsim-run
  std::optional<ServiceRobotView> srsim;
  std::optional<WumpusView> wumpus;
  std::string monitorEndpoint;
  std::optional<commonsense::ConceptStore> conceptNet;
  std::mutex conceptNetMutex;
  std::mutex folderMutex;  // one writer of the plan folder at a time
  httplib::Server http;
  std::atomic<bool> stopping{false};
  int port = 0;

  State(StudioOptions o, KbBackendFactory kb)
      : options(std::move(o)), kbFactory(kb), folder(options.plans) {
    if (options.kbAgent.inbox.empty())
      console = std::make_unique<LocalKbConsole>(std::move(kb));
    else
      console = std::make_unique<AgentKbConsole>(options.kbAgent);
  }
};

namespace {

// Every answer goes through toBrowser: ids beyond 2^53 travel as strings (JsonIds.hpp).
void reply(httplib::Response& res, const json& body, int status = 200) {
  res.status = status;
  res.set_content(toBrowser(body).dump(), "application/json");
}

// Every API handler answers JSON; an error the user can fix is a 400 with its message.
template <typename Handler>
httplib::Server::Handler api(Handler handler) {
  return [handler](const httplib::Request& req, httplib::Response& res) {
    try {
      handler(req, res);
    } catch (const InputError& e) {
      reply(res, {{"error", e.what()}}, 400);
    } catch (const json::exception& e) {
      reply(res, {{"error", std::string("bad JSON request: ") + e.what()}}, 400);
    } catch (const std::exception& e) {
      reply(res, {{"error", e.what()}}, 500);
    }
  };
}

json bodyOf(const httplib::Request& req) {
  if (req.body.empty())
    return json::object();
  json body = json::parse(req.body, nullptr, false);
  if (body.is_discarded())
    throw InputError("the request body is not JSON");
  return fromBrowser(std::move(body));
}

std::string param(const httplib::Request& req, const char* name) {
  if (!req.has_param(name))
    throw InputError(std::string("missing parameter '") + name + "'");
  return req.get_param_value(name);
}

json diagnosticsJson(const std::vector<engine::io::Diagnostic>& diagnostics) {
  json list = json::array();
  for (const auto& d : diagnostics)
    list.push_back(PlanFolder::toJson(d));
  return list;
}

json usesJson(const std::vector<ElementUse>& uses) {
  json list = json::array();
  for (const auto& u : uses)
    list.push_back(PlanFolder::toJson(u));
  return list;
}

json reportJson(const CodegenReport& r) {
  return {
      {"written", r.written},       {"created", r.created},         {"renamed", r.renamed},
      {"retired", r.retired},       {"removed", r.removed},         {"behaviours", r.behaviours},
      {"conditions", r.conditions}, {"constraints", r.constraints}, {"utilities", r.utilities}};
}

// Server-sent events: one `data:` line with the whole snapshot of `source` per change, a ping
// comment every second without one. Source: snapshot() with a "version", waitNewer().
template <typename Source>
void eventStream(StudioServer::State& s, const Source& source, httplib::Response& res) {
  auto seen = std::make_shared<std::uint64_t>(0);
  auto first = std::make_shared<bool>(true);
  res.set_header("Cache-Control", "no-cache");
  res.set_chunked_content_provider(
      "text/event-stream", [&s, &source, seen, first](std::size_t, httplib::DataSink& sink) {
        if (s.stopping.load())
          return false;
        if (!*first) {
          const auto version = source.waitNewer(*seen, std::chrono::milliseconds(1000));
          if (s.stopping.load())
            return false;
          if (version == *seen) {
            const std::string ping = ": ping\n\n";
            return sink.write(ping.data(), ping.size());
          }
        }
        *first = false;
        const json snapshot = source.snapshot();
        *seen = snapshot["version"].get<std::uint64_t>();
        const std::string event = "data: " + toBrowser(snapshot).dump() + "\n\n";
        return sink.write(event.data(), event.size());
      });
}

template <typename View>
View& need(std::optional<View>& view, const char* what) {
  if (!view)
    throw InputError(what);
  return *view;
}

const char* kNoSrsim =
    "no service-robot simulator; start the Studio with --srsim-map MAP "
    "--srsim-connect ADDR [--srsim-commands ADDR]";
const char* kNoWumpus = "no Wumpus server; start the Studio with --wumpus-connect ADDR";

const char* kNoWebApp =
    "<!doctype html><title>KnowTeam Studio</title><h1>KnowTeam Studio</h1>"
    "<p>The web app is not built. Run <code>bash scripts/setup.sh</code> (it runs npm ci and "
    "builds apps/studio/web), or pass <code>--web DIR</code>. The JSON API is at /api/.</p>";

void routes(StudioServer::State& s) {
  auto& http = s.http;

  http.Get("/api/info", api([&s](const httplib::Request&, httplib::Response& res) {
             reply(res, {{"plans", s.folder.root().string()},
                         {"codegenOut", s.options.codegenOut.string()},
                         {"conceptNet", s.conceptNet.has_value()},
                         {"monitor", s.monitor.snapshot()["addresses"]},
                         {"srsim", s.srsim.has_value()},
                         {"srsimControl", s.embedded.has_value()},
                         {"srsimRunning", s.embedded && s.embedded->running()},
                         {"wumpus", s.wumpus.has_value()}});
           }));

  http.Get("/api/tree", api([&s](const httplib::Request&, httplib::Response& res) {
             std::lock_guard lock(s.folderMutex);
             reply(res, s.folder.tree());
           }));

  http.Get("/api/file", api([&s](const httplib::Request& req, httplib::Response& res) {
             std::lock_guard lock(s.folderMutex);
             const std::string path = param(req, "path");
             const std::string text = s.folder.read(path);
             json doc = json::parse(text, nullptr, false);
             reply(res, {{"path", path},
                         {"text", text},
                         {"document", doc.is_discarded() ? json() : doc},
                         {"layout", s.folder.layout(path)}});
           }));

  http.Put("/api/file", api([&s](const httplib::Request& req, httplib::Response& res) {
             std::lock_guard lock(s.folderMutex);
             const json body = bodyOf(req);
             const auto outcome = s.folder.save(param(req, "path"), body.at("document"),
                                                body.value("layout", json()));
             reply(res, {{"saved", outcome.file},
                         {"canonical", outcome.canonical},
                         {"diagnostics", diagnosticsJson(outcome.diagnostics)}});
           }));

  http.Delete("/api/file", api([&s](const httplib::Request& req, httplib::Response& res) {
                std::lock_guard lock(s.folderMutex);
                const std::string path = param(req, "path");
                const auto uses = s.folder.remove(path);
                if (!uses.empty()) {
                  reply(
                      res,
                      {{"error", "'" + path + "' is still used in " + std::to_string(uses.size()) +
                                     " place(s); nothing was deleted"},
                       {"usedBy", usesJson(uses)}},
                      409);
                  return;
                }
                reply(res, {{"deleted", path}});
              }));

  http.Post("/api/validate", api([&s](const httplib::Request& req, httplib::Response& res) {
              std::lock_guard lock(s.folderMutex);
              const json body = bodyOf(req);
              std::optional<std::pair<std::string, std::string>> draft;
              if (body.contains("path") && body.contains("document")) {
                draft.emplace(body["path"].get<std::string>(), body["document"].dump(2));
              }
              reply(res, {{"diagnostics", diagnosticsJson(s.folder.validate(draft))}});
            }));

  http.Get("/api/where-used", api([&s](const httplib::Request& req, httplib::Response& res) {
             std::lock_guard lock(s.folderMutex);
             const std::string text = param(req, "id");
             engine::model::ElementId id = 0;
             try {
               id = std::stoll(text);
             } catch (const std::exception&) {
               throw InputError("id '" + text + "' is not a number");
             }
             reply(res, {{"id", id}, {"usedBy", usesJson(s.folder.whereUsed(id))}});
           }));

  http.Post("/api/codegen", api([&s](const httplib::Request&, httplib::Response& res) {
              std::lock_guard lock(s.folderMutex);
              auto loaded = engine::io::PlanLoader().load({s.folder.root()});
              if (!loaded.ok()) {
                reply(res,
                      {{"error",
                        std::to_string(loaded.errors()) + " error(s) in the plans; fix them first"},
                       {"diagnostics", diagnosticsJson(loaded.diagnostics)}},
                      400);
                return;
              }
              auto report = CodeGenerator().generate(*loaded.model, s.options.codegenOut);
              json body = reportJson(report);
              body["out"] = s.options.codegenOut.string();
              reply(res, body);
            }));

  // The ASP formalism of conditions: the text is checked by clingo in a fresh knowledge base.
  http.Post("/api/asp/check", api([&s](const httplib::Request& req, httplib::Response& res) {
              const json body = bodyOf(req);
              const std::string program = body.at("program").get<std::string>();
              auto kb = s.kbFactory();
              try {
                kb->execute("add base <<END_OF_PROGRAM\n" + program + "\nEND_OF_PROGRAM");
                kb->execute("ground base");
                reply(res, {{"ok", true}, {"message", "clingo accepts the program"}});
              } catch (const Error& e) {
                reply(res, {{"ok", false}, {"message", e.what()}});
              }
            }));

  http.Get("/api/kb", api([&s](const httplib::Request&, httplib::Response& res) {
             reply(res, s.console->state());
           }));
  http.Post("/api/kb", api([&s](const httplib::Request& req, httplib::Response& res) {
              reply(res, s.console->run(bodyOf(req).at("command").get<std::string>()));
            }));
  http.Post("/api/kb/undo", api([&s](const httplib::Request&, httplib::Response& res) {
              reply(res, s.console->undo());
            }));

  http.Get("/api/monitor", api([&s](const httplib::Request&, httplib::Response& res) {
             reply(res, s.monitor.snapshot());
           }));
  http.Get("/api/monitor/events", [&s](const httplib::Request&, httplib::Response& res) {
    eventStream(s, s.monitor, res);
  });

  // The service-robot control panel: the map once, the moving objects as events, commands.
  http.Get("/api/srsim/map", api([&s](const httplib::Request&, httplib::Response& res) {
             reply(res, need(s.srsim, kNoSrsim).map());
           }));
  http.Get("/api/srsim", api([&s](const httplib::Request&, httplib::Response& res) {
             reply(res, need(s.srsim, kNoSrsim).snapshot());
           }));
  // Start and stop: only for the simulator the Studio runs itself (--srsim-run).
  for (const bool run : {true, false}) {
    http.Post(run ? "/api/srsim/start" : "/api/srsim/stop",
              api([&s, run](const httplib::Request&, httplib::Response& res) {
                if (!s.embedded) {
                  throw InputError(
                      "the simulator runs outside the Studio (srsim serve has no pause); start "
                      "the Studio with --srsim-run to start and stop it from here");
                }
                if (run)
                  s.embedded->start();
                else
                  s.embedded->stop();
                reply(res, {{"running", s.embedded->running()}, {"tick", s.embedded->ticks()}});
              }));
  }
  http.Get("/api/srsim/events", [&s](const httplib::Request&, httplib::Response& res) {
    if (!s.srsim) {
      reply(res, {{"error", kNoSrsim}}, 400);
      return;
    }
    eventStream(s, *s.srsim, res);
  });
  http.Post("/api/srsim/command", api([&s](const httplib::Request& req, httplib::Response& res) {
              reply(res, need(s.srsim, kNoSrsim).send(bodyOf(req).at("line").get<std::string>()));
            }));

  // The Wumpus live view.
  http.Get("/api/wumpus", api([&s](const httplib::Request&, httplib::Response& res) {
             reply(res, need(s.wumpus, kNoWumpus).snapshot());
           }));
  http.Get("/api/wumpus/events", [&s](const httplib::Request&, httplib::Response& res) {
    if (!s.wumpus) {
      reply(res, {{"error", kNoWumpus}}, 400);
      return;
    }
    eventStream(s, *s.wumpus, res);
  });

  http.Get("/api/cn", api([&s](const httplib::Request& req, httplib::Response& res) {
             if (!s.conceptNet) {
               throw InputError("no ConceptNet store; start the Studio with --cn-db FILE");
             }
             auto query = commonsense::EdgeQuery::parse(param(req, "q"));
             if (query.limit == 0)
               query.limit = 50;
             json edges = json::array();
             std::lock_guard lock(s.conceptNetMutex);
             const auto found = s.conceptNet->query(query);
             // The same edges as ASP facts (thesis Listing 8.1), for the console to add.
             commonsense::AspTranslator translator(*s.conceptNet);
             for (const auto& e : found) {
               edges.push_back({{"rel", e.rel},
                                {"start", e.start},
                                {"end", e.end},
                                {"weight", e.weight},
                                {"atom", translator.atom(e)}});
             }
             const auto asp = translator.translate(found);
             reply(res, {{"edges", std::move(edges)}, {"asp", asp.program}, {"facts", asp.facts}});
           }));

  if (!s.options.web.empty() && fs::is_regular_file(s.options.web / "index.html")) {
    http.set_mount_point("/", s.options.web.string());
  } else {
    http.Get("/", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(kNoWebApp, "text/html");
    });
  }
}

}  // namespace

std::filesystem::path defaultWebDir() {
  return KNOWTEAM_STUDIO_WEB;
}

StudioServer::StudioServer(StudioOptions options, KbBackendFactory kb) {
  if (options.codegenOut.empty()) {
    options.codegenOut = fs::weakly_canonical(options.plans).parent_path() / "codegen";
  }
  state_ = std::make_unique<State>(std::move(options), std::move(kb));
  if (!state_->options.conceptNet.empty()) {
    state_->conceptNet.emplace(state_->options.conceptNet,
                               commonsense::ConceptStore::Mode::ReadOnly);
  }
  auto& s = *state_;
  if (s.options.srsimRun) {
    if (s.options.srsimMap.empty())
      throw InputError("--srsim-run needs --srsim-map MAP");
    s.embedded.emplace(EmbeddedSimulatorOptions{s.options.srsimMap, s.options.srsimObjects,
                                                s.options.srsimSeed, s.options.srsimTasks});
    s.options.srsimConnect = s.embedded->publishEndpoint();
    s.options.srsimCommands = s.embedded->commandEndpoint();
  }
  if (!s.options.srsimMap.empty()) {
    s.srsim.emplace(ServiceRobotViewOptions{s.options.srsimMap, s.options.srsimObjects,
                                            s.options.srsimConnect, s.options.srsimCommands,
                                            s.options.srsimIdentity, s.options.srsimRobots});
  }
  if (!s.options.wumpusConnect.empty() || !s.options.wumpusWorld.empty())
    s.wumpus.emplace(WumpusViewOptions{s.options.wumpusConnect, s.options.wumpusWorld});
  routes(s);
}

StudioServer::~StudioServer() {
  stop();
}

int StudioServer::bind() {
  auto& s = *state_;
  s.monitor.connect(s.options.connect);
  if (!s.options.listen.empty())
    s.monitorEndpoint = s.monitor.bind(s.options.listen);
  s.monitor.start();
  if (s.srsim)
    s.srsim->start();
  if (s.wumpus)
    s.wumpus->start();
  if (s.options.port == 0) {
    s.port = s.http.bind_to_any_port(s.options.host);
  } else {
    s.port = s.http.bind_to_port(s.options.host, s.options.port) ? s.options.port : -1;
  }
  if (s.port <= 0) {
    throw SystemError("cannot listen on " + s.options.host + ":" + std::to_string(s.options.port));
  }
  return s.port;
}

const std::string& StudioServer::monitorEndpoint() const {
  return state_->monitorEndpoint;
}

void StudioServer::run() {
  state_->http.listen_after_bind();
}

void StudioServer::stop() {
  if (!state_)
    return;
  state_->stopping.store(true);
  state_->monitor.close();
  if (state_->embedded)
    state_->embedded->stop();
  if (state_->srsim)
    state_->srsim->close();
  if (state_->wumpus)
    state_->wumpus->close();
  state_->http.stop();
}

}  // namespace knowteam::studio
