#include "knowteam/engine/runtime/Rule.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace knowteam::engine {

const char* toString(Rule rule) {
  switch (rule) {
    case Rule::Init:
      return "Init";
    case Rule::RoleAlloc:
      return "RoleAlloc";
    case Rule::BSuccess:
      return "BSuccess";
    case Rule::TSuccess:
      return "TSuccess";
    case Rule::STrans:
      return "STrans";
    case Rule::Trans:
      return "Trans";
    case Rule::Alloc:
      return "Alloc";
    case Rule::Adapt:
      return "Adapt";
    case Rule::BAbort:
      return "BAbort";
    case Rule::BRedo:
      return "BRedo";
    case Rule::BProp:
      return "BProp";
    case Rule::PTopFail:
      return "PTopFail";
    case Rule::PRedo:
      return "PRedo";
    case Rule::PAbort:
      return "PAbort";
    case Rule::PReplace:
      return "PReplace";
    case Rule::PProp:
      return "PProp";
    case Rule::NExpand:
      return "NExpand";
  }
  return "?";
}

bool isRepairRule(Rule rule) {
  return rule == Rule::RoleAlloc || priority(rule) >= priority(Rule::BAbort);
}

nlohmann::json RuleApplication::toJson() const {
  return {{"iteration", iteration}, {"time", toSeconds(time)}, {"rule", engine::toString(rule)},
          {"node", node},           {"element", element},      {"detail", detail}};
}

std::string RuleApplication::toString() const {
  return fmt::format("#{} t={:.3f}s {:<9} {}: {}", iteration, toSeconds(time),
                     engine::toString(rule), node, detail);
}

void RuleLog::setListener(Listener listener) {
  std::lock_guard lock(mutex_);
  listener_ = std::move(listener);
}

void RuleLog::add(RuleApplication application) {
  Listener listener;
  {
    std::lock_guard lock(mutex_);
    ++total_;
    if (capacity_ > 0 && entries_.size() >= capacity_) {
      entries_.erase(entries_.begin(), entries_.begin() + static_cast<long>(capacity_ / 2));
    }
    entries_.push_back(application);
    listener = listener_;
  }
  if (listener) {
    listener(application);
  }
}

std::vector<RuleApplication> RuleLog::entries() const {
  std::lock_guard lock(mutex_);
  return entries_;
}

std::size_t RuleLog::total() const {
  std::lock_guard lock(mutex_);
  return total_;
}

std::size_t RuleLog::count(Rule rule) const {
  std::lock_guard lock(mutex_);
  return static_cast<std::size_t>(std::count_if(entries_.begin(), entries_.end(),
                                                [rule](const auto& a) { return a.rule == rule; }));
}

void RuleLog::clear() {
  std::lock_guard lock(mutex_);
  entries_.clear();
}

}  // namespace knowteam::engine
