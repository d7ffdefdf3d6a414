#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace knowteam::engine {

// Key-value store of a running plan or behaviour (2023 ALICA blackboards), and the engine's world
// blackboard that outside code fills. Thread-safe: behaviours write from their own threads.
class Blackboard {
 public:
  void set(const std::string& key, nlohmann::json value);
  std::optional<nlohmann::json> get(const std::string& key) const;
  bool has(const std::string& key) const;
  void erase(const std::string& key);
  std::map<std::string, nlohmann::json> entries() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, nlohmann::json> values_;
};

}  // namespace knowteam::engine
