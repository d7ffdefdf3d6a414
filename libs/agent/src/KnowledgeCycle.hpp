#pragma once

#include <cstdint>
#include <optional>

#include "knowteam/core/Clock.hpp"
#include "knowteam/core/Logger.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::agent {

// Keeps the knowledge base's latest solve current for the ASP conditions and the knowledge
// behaviours, which read it and never solve: solves when the knowledge base changed since the
// last solve and at least `period` has passed since then. An unsatisfiable program is logged once
// per change; the conditions then read no model (they are false).
class KnowledgeCycle {
 public:
  KnowledgeCycle(kb::KnowledgeBase& kb, Clock& clock, Duration period, Logger log);

  // True when it solved.
  bool run();
  std::uint64_t solves() const { return solves_; }

 private:
  kb::KnowledgeBase& kb_;
  Clock& clock_;
  Duration period_;
  Logger log_;
  std::uint64_t seen_ = 0;              // kb.changes() at the last solve
  std::optional<TimePoint> lastSolve_;  // none: never solved
  std::uint64_t solves_ = 0;
};

}  // namespace knowteam::agent
