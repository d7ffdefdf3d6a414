#include "knowteam/engine/runtime/Blackboard.hpp"

namespace knowteam::engine {

void Blackboard::set(const std::string& key, nlohmann::json value) {
  std::lock_guard lock(mutex_);
  values_[key] = std::move(value);
}

std::optional<nlohmann::json> Blackboard::get(const std::string& key) const {
  std::lock_guard lock(mutex_);
  const auto it = values_.find(key);
  if (it == values_.end()) {
    return std::nullopt;
  }
  return it->second;
}

bool Blackboard::has(const std::string& key) const {
  std::lock_guard lock(mutex_);
  return values_.count(key) > 0;
}

void Blackboard::erase(const std::string& key) {
  std::lock_guard lock(mutex_);
  values_.erase(key);
}

std::map<std::string, nlohmann::json> Blackboard::entries() const {
  std::lock_guard lock(mutex_);
  return values_;
}

}  // namespace knowteam::engine
