#include "knowteam/commonsense/RestServer.hpp"

#include <httplib.h>

#include <map>
#include <mutex>
#include <thread>
#include <unordered_map>

#include "knowteam/commonsense/ConceptNetJson.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {

struct RestServer::Impl {
  std::filesystem::path file;
  Logger log;
  httplib::Server server;
  std::mutex mutex;
  // One read-only connection per server thread; SQLite connections must not be shared.
  std::unordered_map<std::thread::id, std::unique_ptr<ConceptStore>> stores;

  ConceptStore& store() {
    std::lock_guard lock(mutex);
    auto& s = stores[std::this_thread::get_id()];
    if (!s) {
      s = std::make_unique<ConceptStore>(file, ConceptStore::Mode::ReadOnly);
    }
    return *s;
  }

  static std::multimap<std::string, std::string> params(const httplib::Request& request) {
    return {request.params.begin(), request.params.end()};
  }

  void answer(httplib::Response& response, const std::function<nlohmann::json()>& body) {
    try {
      response.set_content(body().dump(2), "application/json");
    } catch (const InputError& e) {
      response.status = 400;
      response.set_content(errorResponse(400, e.message()).dump(2), "application/json");
    } catch (const std::exception& e) {
      log.error("request failed: {}", e.what());
      response.status = 500;
      response.set_content(errorResponse(500, e.what()).dump(2), "application/json");
    }
    response.set_header("Access-Control-Allow-Origin", "*");
  }
};

RestServer::RestServer(std::filesystem::path storeFile, Logger log)
    : impl_(std::make_unique<Impl>()) {
  impl_->file = std::move(storeFile);
  impl_->log = std::move(log);
  // Fail now, not at the first request, when the file is not a store.
  impl_->store();
  Impl* impl = impl_.get();
  // Without TCP_NODELAY a keep-alive client waits for the delayed ACK (40 ms) on every answer.
  impl_->server.set_tcp_nodelay(true);
  impl_->server.Get("/query", [impl](const httplib::Request& req, httplib::Response& res) {
    impl->answer(res, [&] { return queryResponse(impl->store(), Impl::params(req)); });
  });
  impl_->server.Get(R"(/c/.+)", [impl](const httplib::Request& req, httplib::Response& res) {
    impl->answer(res, [&] { return nodeResponse(impl->store(), req.path, Impl::params(req)); });
  });
  impl_->server.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (res.status == 404) {
      res.set_content(errorResponse(404, "'" + req.path +
                                             "' is not a path this server answers; "
                                             "try /query?start=/c/en/cup")
                          .dump(2),
                      "application/json");
    }
  });
}

RestServer::~RestServer() {
  stop();
}

int RestServer::bind(const std::string& host, int port) {
  const int bound = port == 0 ? impl_->server.bind_to_any_port(host)
                              : (impl_->server.bind_to_port(host, port) ? port : -1);
  if (bound < 0) {
    throw SystemError("cannot listen on " + host + ":" + std::to_string(port));
  }
  impl_->log.info("serving {} on http://{}:{}", impl_->file.string(), host, bound);
  return bound;
}

void RestServer::run() {
  impl_->server.listen_after_bind();
}

void RestServer::stop() {
  impl_->server.stop();
}

}  // namespace knowteam::commonsense
