#include "knowteam/dialogue/AdmissionControl.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace knowteam::dialogue {

namespace {

double secondsOf(std::int64_t ns) {
  return static_cast<double>(ns) / 1e9;
}

}  // namespace

AdmissionControl::AdmissionControl(const Clock& clock, WallClock wallClock,
                                   AdmissionOptions options, Logger log)
    : wallClock_(wallClock ? std::move(wallClock) : WallClock(wallClockNs)),
      options_(std::move(options)),
      log_(std::move(log)),
      actLog_(options_.actLog, options_.window, wallClock_(), options_.syncActLog, log_),
      rate_(clock, options_.rate) {}

std::string AdmissionControl::staleness(std::int64_t timeNs, std::int64_t nowNs) const {
  // Measured from the latest time the act log knows, should the wall clock have stepped back:
  // acts it has forgotten must stay outside the window.
  const std::int64_t since = std::max(nowNs, actLog_.latestNs());
  if (timeNs < since - options_.window.count()) {
    return fmt::format("sealed {:.1f} s ago, before the {:g} s freshness window",
                       secondsOf(since - timeNs), toSeconds(options_.window));
  }
  if (timeNs > nowNs + options_.skew.count()) {
    return fmt::format("sealed {:.1f} s ahead of this agent's clock, more than the {:g} s allowed",
                       secondsOf(timeNs - nowNs), toSeconds(options_.skew));
  }
  return {};
}

Admission AdmissionControl::admitRequest(const SpeechAct& request, const Peer& from) {
  const std::int64_t now = wallClock_();
  actLog_.forgetOld(now);
  if (std::string why = staleness(request.timeNs, now); !why.empty()) {
    ++staleDropped_;
    log_.warn("dropped stale {} {} from {}: {}", toString(request.performative), request.id,
              from.name, why);
    return {Admission::Verdict::Stale, std::nullopt, std::move(why)};
  }
  if (auto reply = actLog_.replyTo(from.id, request.id)) {
    ++duplicatesAnswered_;
    log_.debug("{} {} from {} seen before: sent its reply {} again", toString(request.performative),
               request.id, from.name, reply->id);
    return {Admission::Verdict::Duplicate, std::move(reply), {}};
  }
  if (std::string why = overRate(from); !why.empty()) {
    return {Admission::Verdict::RateLimited, std::nullopt, std::move(why)};
  }
  return {};
}

std::string AdmissionControl::overRate(const Peer& from) {
  const bool admitted = rate_.admit(from.id);
  std::lock_guard lock(limitedMutex_);
  if (admitted) {
    limited_.erase(from.id);
    return {};
  }
  ++rateLimited_;
  const RateLimit& limit = rate_.limit();
  if (limited_.insert(from.id).second) {  // once a streak: a flood must not flood the log too
    log_.warn("refusing requests from {}: more than {:g} a second (burst {:g})", from.name,
              limit.perSecond, limit.burst);
  }
  return fmt::format(
      "rate limit: {} sent more than {:g} requests a second (burst {:g}); try again later",
      from.name, limit.perSecond, limit.burst);
}

bool AdmissionControl::admitReply(const SpeechAct& reply, const Peer& from) {
  const std::string why = staleness(reply.timeNs, wallClock_());
  if (why.empty()) {
    return true;
  }
  ++staleDropped_;
  log_.warn("dropped stale reply {} to {} from {}: {}", reply.id, reply.answers, from.name, why);
  return false;
}

void AdmissionControl::answered(const SpeechAct& request, const Peer& from,
                                const SpeechAct& reply) {
  actLog_.record(from.id, request, reply, wallClock_());
}

}  // namespace knowteam::dialogue
