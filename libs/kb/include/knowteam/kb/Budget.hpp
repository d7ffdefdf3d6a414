#pragma once

#include <chrono>
#include <cstdint>
#include <optional>

#include "knowteam/core/Error.hpp"

namespace knowteam::kb {

// What one request may cost the knowledge base: the rules (and atoms) its grounding step may
// produce, and how long grounding and solving may take. A request over budget is stopped and
// refused (BudgetExceeded), and the knowledge base is as it was before it. Unset: no limit.
struct Budget {
  std::optional<std::uint64_t> groundRules;  // rules, weight rules and atoms the step produces
  std::optional<std::chrono::milliseconds> groundTime;
  std::optional<std::chrono::milliseconds> solveTime;  // for the solve the request needs

  bool limited() const { return groundRules || groundTime || solveTime; }
};

// A request went over its budget; the message says which limit and by how much.
class BudgetExceeded : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace knowteam::kb
