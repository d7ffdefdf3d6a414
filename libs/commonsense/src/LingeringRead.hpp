#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "Sqlite.hpp"

namespace knowteam::commonsense {

// The read transaction of a read-only store, kept open from one query alone to the next: starting
// one costs SQLite six system calls (lock, hot-journal and size checks, unlock), more than a query.
// While it is open this connection holds SQLite's shared lock, so no other connection or process
// can commit and what it reads is the file's current state; a thread of its own ends it once no
// query came for `idle`, and a query ends and restarts it when it has been open for `maxHold`, so
// writers elsewhere wait at most about that long (their busy timeout covers it).
//
// Every use of the connection holds lock(); the thread touches the connection only under it.
class LingeringRead {
 public:
  using Clock = std::chrono::steady_clock;

  LingeringRead(sqlite::Database& db, Clock::duration idle, Clock::duration maxHold);
  ~LingeringRead();
  LingeringRead(const LingeringRead&) = delete;
  LingeringRead& operator=(const LingeringRead&) = delete;

  std::unique_lock<std::mutex> lock() { return std::unique_lock(mutex_); }
  // With lock() held: makes sure a read transaction is open for a query (begin() reuses the one
  // kept, unless it is older than maxHold) and, after it, keeps it open (keep()).
  void begin();
  void keep();
  // With lock() held: ends a kept transaction (before a ReadSession begins its own).
  void end();

 private:
  void run();

  sqlite::Database& db_;
  const Clock::duration idle_, maxHold_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool open_ = false;      // a transaction is open and kept between queries
  bool idleWait_ = false;  // the thread waits for a transaction to be kept, without a deadline
  bool stop_ = false;
  Clock::time_point began_, lastUse_;
  std::thread thread_;  // last: started when every other member is ready
};

}  // namespace knowteam::commonsense
