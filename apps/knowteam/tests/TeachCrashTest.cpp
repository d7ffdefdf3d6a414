// Teaching survives any crash exactly once (issue 19): the real `knowteam agent` is killed with
// SIGKILL at every durable write of a scripted teaching session (tests/crash/CrashInjector.cpp,
// LD_PRELOAD'ed into it), started again without the injector on the same files, and the teacher
// sends every act of the session again, the very same acts. Each crash point is one run in a
// fresh directory; the runs of a mode are made once and every test below checks one property
// over all of them, naming the crash points where it fails.
//
// Modes: before-sync (killed instead of the N-th fdatasync/fsync of a file under state/: the
// record is written, not synced — what a crash of the process leaves) and torn (the N-th write()
// reaches the file only half, then SIGKILL). A crash-free run in count mode first learns how many
// syncs and writes the session makes, and what it answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <regex>

#include "crash/CrashRun.hpp"
#include "crash/TeachingSession.hpp"

namespace {

using namespace knowteam;
using namespace knowteam::test;
using namespace knowteam::dialogue;

const CrashScenario& scenario() {
  static const CrashScenario made = [] {
    CrashScenario s{Identity::generate("agent"), Identity::generate("alice"), {}};
    s.session = teachingSession(s.teacher.id, s.agent.id, wallClockNs());
    return s;
  }();
  return made;
}

struct Matrix {
  CrashRunResult reference;  // crash-free, in count mode
  std::vector<CrashRunResult> runs;
};

const Matrix& matrixFor(CrashMode mode) {
  static std::map<CrashMode, Matrix> made;
  if (const auto it = made.find(mode); it != made.end()) {
    return it->second;
  }
  const auto start = std::chrono::steady_clock::now();
  Matrix m;
  m.reference = runCrashPoint(scenario(), {CrashMode::Count, 0});
  const std::size_t points = m.reference.points ? m.reference.points->of(mode).size() : 0;
  for (unsigned long at = 1; at <= points; ++at) {
    m.runs.push_back(runCrashPoint(scenario(), {mode, at}));
    std::cout << "  " << m.runs.back().label << ": " << m.runs.back().seconds << " s\n";
  }
  std::cout << toString(mode) << ": " << points << " crash points in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s (the crash-free run " << m.reference.seconds << " s)" << std::endl;
  return made.emplace(mode, std::move(m)).first->second;
}

std::string textOf(const std::optional<SpeechAct>& reply) {
  return reply ? knowteam::test::textOf(reply->content) : "(no reply)";
}

// Guards carry the Inform's number in teaching order, which a crash may shift (a refused
// Inform's number is not kept); the rest of a reply may not change.
std::string withoutGuardNumbers(const std::string& text) {
  static const std::regex number("informed\\([0-9]+,");
  return std::regex_replace(text, number, "informed(_,");
}

const Status* statusOf(const std::optional<SpeechAct>& reply) {
  return reply ? std::get_if<Status>(&reply->content) : nullptr;
}

std::vector<std::string> inAll(const std::optional<SpeechAct>& reply) {
  const auto* answer = reply ? std::get_if<Answer>(&reply->content) : nullptr;
  return answer ? answer->inAll : std::vector<std::string>{"(no answer)"};
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) {
    out += (out.empty() ? "" : " ") + w;
  }
  return out;
}

template <typename T>
std::size_t countOf(const std::vector<T>& values, const T& value) {
  return static_cast<std::size_t>(std::count(values.begin(), values.end(), value));
}

// Checks one property in every run: `check` says what is wrong with a run (nothing: fine).
template <typename Check>
void expectInEveryRun(const Matrix& m, Check check) {
  ASSERT_FALSE(m.runs.empty()) << "no crash points: " << joined(m.reference.problems);
  std::string report;
  std::size_t failing = 0;
  for (const auto& run : m.runs) {
    const std::vector<std::string> wrong = check(run);
    if (!wrong.empty()) {
      ++failing;
      report += run.label + ":\n";
      for (const auto& w : wrong) {
        report += "    " + w + "\n";
      }
    }
  }
  EXPECT_EQ(failing, 0u) << "at " << failing << " of " << m.runs.size() << " crash points:\n"
                         << report;
}

class TeachCrash : public ::testing::TestWithParam<CrashMode> {
 protected:
  const Matrix& matrix() const { return matrixFor(GetParam()); }
  const std::vector<SessionAct>& session() const { return scenario().session; }
};

TEST_P(TeachCrash, TheCrashFreeSessionTeachesWhatItShouldAndCountsItsCrashPoints) {
  const CrashRunResult& reference = matrix().reference;
  EXPECT_TRUE(reference.problems.empty()) << joined(reference.problems);
  ASSERT_TRUE(reference.points && reference.points->complete)
      << "the injector's count did not end with the totals: " << reference.firstLog;
  EXPECT_FALSE(reference.points->of(GetParam()).empty());
  const auto expected = expectedReplies(scenario().teacher.id);
  for (std::size_t i = 0; i < session().size(); ++i) {
    EXPECT_EQ(textOf(reference.before[i]), expected[i]) << session()[i].name;
    EXPECT_EQ(textOf(reference.after[i]), expected[i]) << session()[i].name << ", sent again";
  }
  EXPECT_EQ(inAll(reference.final), expectedKnowledge());
  EXPECT_EQ(reference.sessionTaskNumbers, std::vector<std::uint64_t>{1});
}

TEST_P(TeachCrash, EveryCrashPointKillsTheAgentWhichThenStartsAgainAndAnswers) {
  expectInEveryRun(matrix(), [](const CrashRunResult& r) {
    std::vector<std::string> wrong = r.problems;
    if (!r.died) {
      wrong.push_back("the first agent was not killed: " + r.firstExit);
    }
    return wrong;
  });
}

TEST_P(TeachCrash, EveryActRepliedBeforeTheCrashGetsItsOriginalReplyAfterTheRestart) {
  const auto& acts = session();
  expectInEveryRun(matrix(), [&](const CrashRunResult& r) {
    std::vector<std::string> wrong;
    for (std::size_t i = 0; i < acts.size(); ++i) {
      if (!r.before[i] || !r.restarted) {
        continue;
      }
      if (textOf(r.after[i]) != textOf(r.before[i])) {
        wrong.push_back(acts[i].name + ": before the crash '" + textOf(r.before[i]) +
                        "', after it '" + textOf(r.after[i]) + "'");
      } else if (r.after[i]->id != r.before[i]->id) {
        wrong.push_back(acts[i].name + ": the same content in a new reply act (id " +
                        std::to_string(r.after[i]->id) + ", first " +
                        std::to_string(r.before[i]->id) + ")");
      }
    }
    return wrong;
  });
}

TEST_P(TeachCrash, EveryAcknowledgedInformIsInForceWhenTheAgentStartsAgain) {
  const auto& acts = session();
  expectInEveryRun(matrix(), [&](const CrashRunResult& r) {
    std::vector<std::string> wrong;
    const auto known = inAll(r.atRestart);
    for (std::size_t i = 0; i < acts.size(); ++i) {
      const Status* status = statusOf(r.before[i]);
      if (!acts[i].isInform() || status == nullptr || !r.restarted) {
        continue;
      }
      const auto records = countOf(r.taughtAtRestart, acts[i].act.id);
      if (records != (status->accepted ? 1u : 0u)) {
        wrong.push_back(acts[i].name + " was answered '" + textOf(r.before[i]) +
                        "', and the journal holds " + std::to_string(records) +
                        " teach records of it after the restart");
      }
      for (const auto& atom : status->accepted ? acts[i].shows : std::vector<std::string>{}) {
        if (countOf(known, atom) == 0) {
          wrong.push_back(acts[i].name + " was acknowledged, but " + atom +
                          " does not hold after the restart (in all models: " + joined(known) +
                          ")");
        }
      }
    }
    return wrong;
  });
}

TEST_P(TeachCrash, NoInformIsTaughtTwiceAndEveryActIsLoggedOnce) {
  const auto& acts = session();
  const auto& reference = matrix().reference;
  expectInEveryRun(matrix(), [&](const CrashRunResult& r) {
    std::vector<std::string> wrong;
    if (r.taughtAtEnd.size() != reference.taughtAtEnd.size()) {
      wrong.push_back("the journal holds " + std::to_string(r.taughtAtEnd.size()) +
                      " teach records, the crash-free run's " +
                      std::to_string(reference.taughtAtEnd.size()));
    }
    for (const auto& step : acts) {
      const auto taught = countOf(r.taughtAtEnd, step.act.id);
      const auto once = countOf(reference.taughtAtEnd, step.act.id);
      if (taught != once) {
        wrong.push_back(step.name + ": " + std::to_string(taught) +
                        " teach records, the crash-free run's " + std::to_string(once));
      }
      if (const auto logged = countOf(r.loggedAtEnd, step.act.id); logged != 1) {
        wrong.push_back(step.name + ": " + std::to_string(logged) + " act-log records");
      }
    }
    return wrong;
  });
}

TEST_P(TeachCrash, EveryCommandIsQueuedOnceAndHandedOnAgainOnlyWhenItsTakingWasLost) {
  // docs/formats/task-log.md: a task is taken only once it was handed on, so a crash between the
  // two hands it on again after the restart, with the same number; it is never queued twice and
  // never lost.
  const auto& acts = session();
  const auto command = static_cast<std::size_t>(
      std::find_if(acts.begin(), acts.end(), [](const auto& a) { return a.isCommand(); }) -
      acts.begin());
  ASSERT_LT(command, acts.size());
  expectInEveryRun(matrix(), [&](const CrashRunResult& r) {
    std::vector<std::string> wrong;
    const auto& numbers = r.sessionTaskNumbers;
    const bool oneNumber =
        !numbers.empty() && std::all_of(numbers.begin(), numbers.end(),
                                        [&](std::uint64_t n) { return n == numbers.front(); });
    const bool takingLost = r.crashFile.find(".tasks") != std::string::npos;
    if (!oneNumber || (numbers.size() > 1 && !takingLost) || numbers.size() > 2) {
      wrong.push_back(acts[command].name + "'s task was handed on " +
                      std::to_string(numbers.size()) + " times in both runs (answered '" +
                      textOf(r.before[command]) + "' before the crash, '" +
                      textOf(r.after[command]) + "' after it)");
    }
    return wrong;
  });
}

TEST_P(TeachCrash, TheRestartedAgentReportsOnlyDamageACrashLeavesAndRepairsIt) {
  const bool torn = GetParam() == CrashMode::Torn;
  expectInEveryRun(matrix(), [&](const CrashRunResult& r) {
    std::vector<std::string> wrong;
    for (const auto& report : r.damageReports) {
      const bool tornTail = report.find("torn last line") != std::string::npos ||
                            report.find("torn header") != std::string::npos;
      if (!torn || !tornTail) {
        wrong.push_back("reported: " + report);
      }
    }
    // A torn temporary file of a rewrite is never renamed into place: nothing to report.
    const bool tornTemporary = r.crashFile.find(".tmp") != std::string::npos;
    if (torn && r.died && r.damageReports.empty() && !tornTemporary) {
      wrong.push_back("the torn write went unreported");
    }
    if (!r.damageReports.empty() && r.keptAside.empty()) {
      wrong.push_back("damage reported, but no damaged file kept aside");
    }
    if (r.damageAtEnd) {
      wrong.push_back("still damaged at the end: " + *r.damageAtEnd);
    }
    return wrong;
  });
}

TEST_P(TeachCrash, AfterTheResendTheAgentKnowsWhatTheCrashFreeSessionTaught) {
  const auto& acts = session();
  const auto& reference = matrix().reference;
  expectInEveryRun(matrix(), [&](const CrashRunResult& r) {
    std::vector<std::string> wrong;
    if (!r.restarted) {
      return wrong;  // reported by EveryCrashPointKillsTheAgentWhichThenStartsAgainAndAnswers
    }
    if (inAll(r.final) != inAll(reference.final)) {
      wrong.push_back("in all models: " + joined(inAll(r.final)) +
                      "; crash-free: " + joined(inAll(reference.final)));
    }
    for (std::size_t i = 0; i < acts.size(); ++i) {
      const std::string got = withoutGuardNumbers(textOf(r.after[i]));
      if (got != withoutGuardNumbers(textOf(reference.after[i]))) {
        wrong.push_back(acts[i].name + " answered '" + textOf(r.after[i]) + "'; crash-free: '" +
                        textOf(reference.after[i]) + "'");
      }
    }
    return wrong;
  });
}

INSTANTIATE_TEST_SUITE_P(Modes, TeachCrash,
                         ::testing::Values(CrashMode::BeforeSync, CrashMode::Torn),
                         [](const ::testing::TestParamInfo<CrashMode>& param) {
                           return param.param == CrashMode::Torn ? "Torn" : "BeforeSync";
                         });

}  // namespace
