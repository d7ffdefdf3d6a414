#include "SolverResults.hpp"

namespace knowteam::engine {

void SolverResults::storeOwn(const Key& key, SolverValue value, TimePoint now) {
  std::lock_guard lock(mutex_);
  own_.insert_or_assign(key, Entry{std::move(value), now});
}

void SolverResults::storeShared(const SolverResult& message, TimePoint now) {
  if (message.sender == self_) {
    return;
  }
  std::lock_guard lock(mutex_);
  for (const auto& v : message.vars) {
    if (auto value = SolverValue::decode(v.value)) {
      shared_[{v.id, v.sort}].insert_or_assign(message.sender, Entry{std::move(*value), now});
    }
  }
}

std::optional<SolverResult> SolverResults::ownToShare(TimePoint now, Duration lifetime) const {
  std::lock_guard lock(mutex_);
  SolverResult out{self_, {}};
  for (const auto& [key, entry] : own_) {
    if (now - entry.at <= lifetime) {
      out.vars.push_back(SolverVar{key.first, key.second, entry.value.encode()});
    }
  }
  if (out.vars.empty()) {
    return std::nullopt;
  }
  return out;
}

void SolverResults::expire(TimePoint now, Duration lifetime) {
  std::lock_guard lock(mutex_);
  std::erase_if(own_, [&](const auto& kv) { return now - kv.second.at > lifetime; });
  for (auto it = shared_.begin(); it != shared_.end();) {
    std::erase_if(it->second, [&](const auto& kv) { return now - kv.second.at > lifetime; });
    it = it->second.empty() ? shared_.erase(it) : std::next(it);
  }
}

std::optional<SolverValue> SolverResults::own(const Key& key) const {
  std::lock_guard lock(mutex_);
  const auto it = own_.find(key);
  if (it == own_.end()) {
    return std::nullopt;
  }
  return it->second.value;
}

std::vector<KnownValue> SolverResults::shared(const Key& key) const {
  std::lock_guard lock(mutex_);
  std::vector<KnownValue> out;
  if (const auto it = shared_.find(key); it != shared_.end()) {
    for (const auto& [agent, entry] : it->second) {
      out.push_back(KnownValue{agent, entry.value});
    }
  }
  return out;
}

}  // namespace knowteam::engine
