#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "knowteam/core/Time.hpp"
#include "knowteam/engine/model/ElementId.hpp"

namespace knowteam::engine {

// The rules of the rule book (thesis §3.4.2), in priority order: first the operational rules,
// then the repair rules, cheapest repair first.
enum class Rule {
  Init,
  RoleAlloc,
  BSuccess,
  TSuccess,
  STrans,
  Trans,
  Alloc,
  Adapt,
  BAbort,
  BRedo,
  BProp,
  PTopFail,
  PRedo,
  PAbort,
  PReplace,
  PProp,
  NExpand,
};

const char* toString(Rule rule);
// Lower is applied first.
inline int priority(Rule rule) {
  return static_cast<int>(rule);
}
bool isRepairRule(Rule rule);

// One application of a rule: when, where in the tree, and what it did.
struct RuleApplication {
  std::uint64_t iteration = 0;
  TimePoint time{};
  Rule rule = Rule::Init;
  std::string node;              // path of the running plan, e.g. "ServeMaster/Operate"
  model::ElementId element = 0;  // plan or behaviour the rule applied to
  std::string detail;

  nlohmann::json toJson() const;
  // "#12 t=0.400s Trans    ServeMaster: Stop -> Spawn"
  std::string toString() const;
};

// The structured log of every rule application: kept in memory (bounded) and handed to a
// listener as it happens.
class RuleLog {
 public:
  using Listener = std::function<void(const RuleApplication&)>;

  explicit RuleLog(std::size_t capacity = 10000) : capacity_(capacity) {}
  void setListener(Listener listener);
  void add(RuleApplication application);
  std::vector<RuleApplication> entries() const;
  std::size_t total() const;
  // Number of applications of `rule` kept in memory.
  std::size_t count(Rule rule) const;
  void clear();

 private:
  mutable std::mutex mutex_;
  std::size_t capacity_;
  std::vector<RuleApplication> entries_;
  std::size_t total_ = 0;
  Listener listener_;
};

}  // namespace knowteam::engine
