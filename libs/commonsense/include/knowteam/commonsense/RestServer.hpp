#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "knowteam/core/Logger.hpp"

namespace knowteam::commonsense {

// An HTTP server answering ConceptNet's REST API (/query, /c/...) from a store file, read-only.
// Each request thread opens its own store connection, so requests never wait for each other.
class RestServer {
 public:
  explicit RestServer(std::filesystem::path storeFile, Logger log = {});
  ~RestServer();
  RestServer(const RestServer&) = delete;
  RestServer& operator=(const RestServer&) = delete;

  // Binds to host:port (port 0: any free port) and returns the port. Throws SystemError.
  int bind(const std::string& host, int port);
  // Serves until stop(); call bind() first.
  void run();
  // Safe from any thread, also before run() has started.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace knowteam::commonsense
