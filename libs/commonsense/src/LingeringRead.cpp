#include "LingeringRead.hpp"

#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {

LingeringRead::LingeringRead(sqlite::Database& db, Clock::duration idle, Clock::duration maxHold)
    : db_(db), idle_(idle), maxHold_(maxHold), thread_([this] { run(); }) {}

LingeringRead::~LingeringRead() {
  {
    const auto held = lock();
    stop_ = true;
    changed_.notify_all();
  }
  thread_.join();
  end();
}

void LingeringRead::begin() {
  const auto now = Clock::now();
  if (open_ && now - began_ > maxHold_) {
    end();
  }
  if (!open_) {
    db_.exec("BEGIN");  // deferred: the shared lock is taken by the query's first read
    began_ = now;
  }
  open_ = false;  // the query's now, until keep()
}

void LingeringRead::keep() {
  open_ = true;
  lastUse_ = Clock::now();
  if (idleWait_) {
    changed_.notify_one();  // otherwise the thread wakes at its deadline and looks again
  }
}

void LingeringRead::end() {
  if (!open_) {
    return;
  }
  open_ = false;
  try {
    db_.exec("COMMIT");
  } catch (const Error&) {
    // Ending a read transaction cannot lose anything; the next BEGIN would say what is wrong.
  }
}

void LingeringRead::run() {
  auto held = lock();
  while (!stop_) {
    if (!open_) {
      idleWait_ = true;
      changed_.wait(held);
      idleWait_ = false;
      continue;
    }
    const auto deadline = lastUse_ + idle_;
    if (Clock::now() >= deadline) {
      end();
      continue;
    }
    changed_.wait_until(held, deadline);
  }
}

}  // namespace knowteam::commonsense
