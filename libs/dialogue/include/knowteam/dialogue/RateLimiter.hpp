#pragma once

#include <mutex>
#include <unordered_map>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/core/Clock.hpp"

namespace knowteam::dialogue {

// How many requests a peer may send: `perSecond` on average, `burst` at once. perSecond 0: any
// number.
struct RateLimit {
  double perSecond = 50;
  double burst = 100;
};

// A token bucket per sender on the Clock: each request takes a token, tokens come back at
// `perSecond` up to `burst`. Thread-safe.
class RateLimiter {
 public:
  // Throws InputError for a negative rate or, with a rate, a burst below 1.
  RateLimiter(const Clock& clock, RateLimit limit);

  // Takes a token from `sender`'s bucket; false if it has none left (the request is refused).
  bool admit(AgentId sender);
  const RateLimit& limit() const { return limit_; }

 private:
  struct Bucket {
    double tokens = 0;
    TimePoint filled;  // when `tokens` was last brought up to date
  };

  const Clock& clock_;
  RateLimit limit_;
  std::mutex mutex_;
  std::unordered_map<AgentId, Bucket> buckets_;  // one per known peer that has sent something
};

}  // namespace knowteam::dialogue
