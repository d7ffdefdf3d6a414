#include "knowteam/dialogue/RateLimiter.hpp"

#include <algorithm>
#include <string>

#include "knowteam/core/Error.hpp"

namespace knowteam::dialogue {

RateLimiter::RateLimiter(const Clock& clock, RateLimit limit) : clock_(clock), limit_(limit) {
  if (limit_.perSecond < 0 || (limit_.perSecond > 0 && limit_.burst < 1)) {
    throw InputError(
        "a rate limit needs a rate of at least 0 a second and a burst of at least 1 (" +
        std::to_string(limit_.perSecond) + " a second, burst " + std::to_string(limit_.burst) +
        ")");
  }
}

bool RateLimiter::admit(AgentId sender) {
  if (limit_.perSecond == 0) {
    return true;
  }
  const TimePoint now = clock_.now();
  std::lock_guard lock(mutex_);
  auto [it, fresh] = buckets_.try_emplace(sender, Bucket{limit_.burst, now});
  Bucket& bucket = it->second;
  if (!fresh) {
    const double earned =
        toSeconds(std::max(now - bucket.filled, Duration::zero())) * limit_.perSecond;
    bucket.tokens = std::min(limit_.burst, bucket.tokens + earned);
    bucket.filled = now;
  }
  if (bucket.tokens < 1) {
    return false;
  }
  bucket.tokens -= 1;
  return true;
}

}  // namespace knowteam::dialogue
