#pragma once

// ZeroMQ hands a message between the threads of one process (over inproc://, and as frames that
// reference a publisher's memory) through its own lock-free queues. libzmq is not built with
// ThreadSanitizer, so TSan cannot see that synchronisation and reports the subscriber's reads of
// what the publisher wrote as races. Under TSan, a publisher releases and a subscriber acquires
// one token around every message, which tells TSan what ZeroMQ guarantees: what was written
// before a send is visible after the receive. Without TSan both are empty.
#if defined(__SANITIZE_THREAD__)
#define KNOWTEAM_NET_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define KNOWTEAM_NET_TSAN 1
#endif
#endif

#ifdef KNOWTEAM_NET_TSAN
extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);
#endif

namespace knowteam::net::detail {

#ifdef KNOWTEAM_NET_TSAN
inline char tsanHandOffToken = 0;
inline void handOffRelease() {
  __tsan_release(&tsanHandOffToken);
}
inline void handOffAcquire() {
  __tsan_acquire(&tsanHandOffToken);
}
#else
inline void handOffRelease() {}
inline void handOffAcquire() {}
#endif

}  // namespace knowteam::net::detail
