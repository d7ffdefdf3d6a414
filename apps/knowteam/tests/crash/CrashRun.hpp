#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "TeachingSession.hpp"
#include "knowteam/dialogue/Identity.hpp"

namespace knowteam::test {

// Where the crash injector (CrashInjector.cpp) stops the agent: count only (a crash-free run
// that learns the crash points), or SIGKILL at the `at`-th sync (before-sync) or write (torn).
enum class CrashMode { Count, BeforeSync, Torn };
const char* toString(CrashMode mode);

struct Injection {
  CrashMode mode = CrashMode::Count;
  unsigned long at = 0;
};

// Who takes part and what is said, the same in every run.
struct CrashScenario {
  dialogue::Identity agent;
  dialogue::Identity teacher;
  std::vector<SessionAct> session;
};

// The durable writes of a crash-free session, as the injector counted them.
struct CrashPoints {
  std::vector<std::string> syncs;   // the file of each sync, in order
  std::vector<std::string> writes;  // the file of each write, in order
  bool complete = false;            // the totals line came: the run ended normally
  const std::vector<std::string>& of(CrashMode mode) const {
    return mode == CrashMode::Torn ? writes : syncs;
  }
};

// What one run (one crash point) saw: the session up to the crash under the injector, then the
// agent started again on the same files without it, and every act of the session sent again.
struct CrashRunResult {
  Injection injection;
  std::string label;  // "before-sync 7 (sync of agent.journal, I5 fact awaiting its reply)"
  std::vector<std::optional<dialogue::SpeechAct>> before;  // per act: its reply before the crash
  bool died = false;
  std::string diedDuring;  // "startup", an act's name, "C8 command (its task)"
  std::string firstExit;   // how the first process ended
  bool restarted = false;
  std::optional<dialogue::SpeechAct> atRestart;  // the check query, before anything is resent
  std::vector<std::uint64_t> taughtAtRestart;    // teach records' act ids when it started again
  std::vector<std::optional<dialogue::SpeechAct>> after;  // per act: its reply after the restart
  std::optional<dialogue::SpeechAct> final;               // the check query at the end
  std::vector<std::uint64_t> taughtAtEnd;
  std::vector<std::uint64_t> loggedAtEnd;
  std::optional<std::string> damageAtEnd;  // in the journal or the act log, read at the end
  std::vector<std::string> damageReports;  // what the restarted agent logged about damage
  std::vector<std::string> keptAside;      // state/*.damaged-*
  // N of every "task N from alice: bring ..." line in both runs, in order.
  std::vector<std::uint64_t> sessionTaskNumbers;
  std::string crashFile;  // the file written when the agent was killed (empty: not killed)
  std::vector<std::string> problems;  // what kept the run from being checked fully
  std::string firstLog, restartLog;   // the agent's standard error, for reports
  std::optional<CrashPoints> points;  // count mode: what the injector counted
  double seconds = 0;
};

// Runs the scenario once in a fresh sandbox with this injection.
CrashRunResult runCrashPoint(const CrashScenario& scenario, Injection injection);

}  // namespace knowteam::test
