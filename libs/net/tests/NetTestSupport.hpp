#pragma once

// Helpers for libs/net's tests: waiting on conditions (never on time alone) and entering
// network namespaces that a test creates itself.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace knowteam::net::test {

// Things that handlers received, and a way to wait until enough arrived.
template <typename T>
class Inbox {
 public:
  void push(T value) {
    {
      std::lock_guard lock(mutex_);
      items_.push_back(std::move(value));
    }
    changed_.notify_all();
  }
  // True when at least n items arrived within the timeout.
  bool waitFor(std::size_t n, std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
    return waitUntil([n](const std::vector<T>& items) { return items.size() >= n; }, timeout);
  }
  // True when `holds(items)` became true within the timeout.
  template <typename Predicate>
  bool waitUntil(Predicate holds, std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return holds(items_); });
  }
  std::vector<T> items() const {
    std::lock_guard lock(mutex_);
    return items_;
  }
  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return items_.size();
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<T> items_;
};

// PUB/SUB loses what is sent before the subscription reaches the publisher ("slow joiner").
// Sends probes until `arrived()` holds, waiting on `inbox`-like condition via `wait`, at most
// `attempts` times. Returns whether it arrived.
inline bool primeUntil(const std::function<void()>& sendProbe,
                       const std::function<bool(std::chrono::milliseconds)>& waitArrived,
                       int attempts = 500) {
  for (int i = 0; i < attempts; ++i) {
    sendProbe();
    if (waitArrived(std::chrono::milliseconds(20))) {
      return true;
    }
  }
  return false;
}

// Runs a shell command (for `ip`); returns its exit status.
int run(const std::string& command);

// Why namespace tests cannot run here, or nullopt when they can (root, unshare works, `ip` exists).
std::optional<std::string> namespaceTestsUnavailable();

// Moves the calling thread (only it) into a fresh network namespace with `lo` up, multicast on
// and a multicast route; threads and processes it starts from now on live there too.
// Returns an error text, or nullopt on success.
std::optional<std::string> enterFreshNetworkNamespace();

// Moves the calling thread into the named namespace (ip netns). Error text or nullopt.
std::optional<std::string> enterNamedNetworkNamespace(const std::string& name);

// Three "hosts", each a network namespace with one veth link to a bridge in a fourth namespace
// (the switch); host i has address 10.231.0.(i+1). The test creates them and the destructor
// removes them, also when the test fails.
class ThreeHosts {
 public:
  ThreeHosts();
  ~ThreeHosts();
  ThreeHosts(const ThreeHosts&) = delete;
  ThreeHosts& operator=(const ThreeHosts&) = delete;

  std::string host(int i) const;
  static std::string ip(int i);
  // Error text or nullopt.
  std::optional<std::string> create();
  // Cuts or restores host i's link at the switch. Error text or nullopt.
  std::optional<std::string> setLink(int i, bool up);

 private:
  std::optional<std::string> make(const std::string& ns);
  std::string prefix_;
  std::vector<std::string> created_;
};

}  // namespace knowteam::net::test
