#include "TeamState.hpp"

#include <algorithm>

namespace knowteam::launch {

TeamState::TeamState(std::vector<ChildRules> children, TimePoint start, Duration grace)
    : grace_(grace) {
  for (auto& rules : children) {
    children_.push_back(Child{std::move(rules), Phase::waiting, start, 0, std::nullopt});
  }
}

std::vector<std::size_t> TeamState::dueToStart(TimePoint now) {
  std::vector<std::size_t> due;
  for (std::size_t i = 0; i < children_.size(); ++i) {
    if (children_[i].phase == Phase::waiting && children_[i].due <= now) {
      children_[i].phase = Phase::running;
      due.push_back(i);
    }
  }
  return due;
}

TeamState::AfterEnd TeamState::ended(std::size_t index, ExitStatus status, TimePoint now) {
  Child& child = children_[index];
  AfterEnd after;
  if (stopping()) {
    child.phase = Phase::done;
    return after;
  }
  const bool wantsRespawn = child.rules.respawn && status.kind != ExitStatus::Kind::notStarted;
  if (wantsRespawn && child.rules.maxRespawns && child.respawns >= *child.rules.maxRespawns) {
    after.outOfRespawns = true;
    after.respawns = child.respawns;
  } else if (wantsRespawn) {
    child.phase = Phase::waiting;
    child.due = now + child.rules.respawnDelay;
    after.respawn = true;
    after.delay = child.rules.respawnDelay;
    after.respawns = ++child.respawns;
    return after;
  }
  endForGood(child, status, after, now);
  return after;
}

void TeamState::endForGood(Child& child, ExitStatus status, AfterEnd& after, TimePoint now) {
  child.phase = Phase::done;
  if (!status.success()) {
    child.failure = status;
  }
  if (child.rules.required) {
    requiredEnd_ = static_cast<std::size_t>(&child - children_.data());
    requiredStatus_ = status;
    after.stopTeam = true;
    beginStop(StopReason::required, now);
  }
}

void TeamState::beginStop(StopReason reason, TimePoint now) {
  stop_ = reason;
  killAt_ = now + grace_;
  for (auto& child : children_) {
    if (child.phase == Phase::waiting) {
      child.phase = Phase::done;  // a pending respawn is cancelled
    }
  }
}

TeamState::OnSignal TeamState::signalled(TimePoint now) {
  if (!stopping()) {
    beginStop(StopReason::signal, now);
    return OnSignal::stop;
  }
  killAt_ = std::min(killAt_, now);
  return OnSignal::kill;
}

bool TeamState::killDue(TimePoint now) const {
  return stopping() && !killSent_ && now >= killAt_ && running() > 0;
}

void TeamState::killing() {
  killSent_ = true;
  for (const auto& child : children_) {
    if (child.phase == Phase::running) {
      killed_.push_back(child.rules.name);
    }
  }
}

std::size_t TeamState::running() const {
  return static_cast<std::size_t>(
      std::count_if(children_.begin(), children_.end(),
                    [](const Child& c) { return c.phase == Phase::running; }));
}

std::optional<TimePoint> TeamState::nextWakeUp() const {
  std::optional<TimePoint> next;
  const auto consider = [&next](TimePoint t) { next = next ? std::min(*next, t) : t; };
  for (const auto& child : children_) {
    if (child.phase == Phase::waiting) {
      consider(child.due);
    }
  }
  if (stopping() && !killSent_ && running() > 0) {
    consider(killAt_);
  }
  return next;
}

bool TeamState::finished() const {
  return std::all_of(children_.begin(), children_.end(),
                     [](const Child& c) { return c.phase == Phase::done; });
}

int TeamState::exitCode() const {
  return outcome().empty() ? 0 : 1;
}

std::string TeamState::outcome() const {
  std::vector<std::string> reasons;
  if (stop_ == StopReason::required) {
    reasons.push_back("required agent " + children_[*requiredEnd_].rules.name + " " +
                      requiredStatus_.describe());
  }
  for (const auto& name : killed_) {
    reasons.push_back(name + " had to be killed");
  }
  for (std::size_t i = 0; i < children_.size(); ++i) {
    if (children_[i].failure && i != requiredEnd_) {
      reasons.push_back(children_[i].rules.name + " " + children_[i].failure->describe());
    }
  }
  std::string text;
  for (const auto& reason : reasons) {
    text += (text.empty() ? "" : "; ") + reason;
  }
  return text;
}

}  // namespace knowteam::launch
