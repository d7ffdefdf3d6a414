#include "CrashRun.hpp"

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "AgentSandbox.hpp"
#include "TeacherClient.hpp"

namespace knowteam::test {

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using namespace dialogue;

constexpr auto kPatience = 20s;  // bound of every run's waits for what is due to happen

SteadyTime deadlineIn(std::chrono::steady_clock::duration d) {
  return std::chrono::steady_clock::now() + d;
}

bool isReadiness(const std::string& line) {
  return line.find(") listening: inbox ") != std::string::npos;
}

// `knowteam agent` prints "task N from NAME: TASK PARAMETERS" when its operator takes a task.
bool isTaskLine(const std::string& line, const std::string& task) {
  static const std::regex pattern("^task [0-9]+ from [^:]+: (.*)$");
  std::smatch match;
  return std::regex_match(line, match, pattern) && match[1] == task;
}

void addTaskNumbers(const std::string& output, const std::string& task,
                    std::vector<std::uint64_t>& numbers) {
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    if (isTaskLine(line, task)) {
      numbers.push_back(std::stoull(line.substr(5, line.find(' ', 5) - 5)));
    }
  }
}

std::vector<std::string> linesWith(const std::string& text, const std::string& part) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    if (line.find(part) != std::string::npos) {
      out.push_back(line);
    }
  }
  return out;
}

fs::path countFileOf(const AgentSandbox& box) {
  return box.dir() / "crash-points.txt";
}

std::map<std::string, std::string> environmentFor(Injection injection, const AgentSandbox& box) {
  const char* asan = std::getenv("ASAN_OPTIONS");
  std::map<std::string, std::string> env = {
      {"LD_PRELOAD", KNOWTEAM_CRASH_INJECTOR},
      {"KNOWTEAM_CRASH_DIR", box.stateDir().string()},
      // The injector is preloaded ahead of a sanitizer's runtime (sanitizer builds).
      {"ASAN_OPTIONS", std::string(asan ? asan : "") + ":verify_asan_link_order=0"},
  };
  if (injection.mode == CrashMode::Count) {
    env["KNOWTEAM_CRASH_COUNT_FILE"] = countFileOf(box).string();
  } else {
    env["KNOWTEAM_CRASH_MODE"] = toString(injection.mode);
    env["KNOWTEAM_CRASH_AT"] = std::to_string(injection.at);
  }
  return env;
}

// "sync 3 /tmp/kt-crash-x/state/agent.journal" lines, then "total syncs S writes W".
CrashPoints readCrashPoints(const fs::path& file, const fs::path& dir) {
  CrashPoints points;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string kind, number, path;
    words >> kind >> number >> path;
    const std::string where = fs::path(path).lexically_relative(dir).string();
    if (kind == "sync") {
      points.syncs.push_back(where);
    } else if (kind == "write") {
      points.writes.push_back(where);
    } else if (kind == "total") {
      points.complete = true;
    }
  }
  return points;
}

// What the injector said when it killed: "sync 7 (/tmp/.../state/agent.journal)".
std::string killPoint(const std::string& log, const fs::path& dir) {
  static const std::regex pattern("SIGKILL at (sync|write) ([0-9]+) \\((.*)\\)");
  std::smatch match;
  if (!std::regex_search(log, match, pattern)) {
    return "no SIGKILL from the injector";
  }
  return std::string(match[1]) + " of " +
         fs::path(std::string(match[3])).lexically_relative(dir).string();
}

void runUntilTheCrash(const CrashScenario& scenario, const AgentSandbox& box, Injection injection,
                      CrashRunResult& r) {
  auto agent = box.startAgent(environmentFor(injection, box), "first.log");
  const SteadyTime deadline = deadlineIn(kPatience);
  r.before.assign(scenario.session.size(), std::nullopt);
  if (!agent->waitForLine(isReadiness, deadline)) {
    r.diedDuring = "startup";
  } else {
    TeacherClient client(scenario.teacher, scenario.agent, box.inbox(), box.outbox());
    for (std::size_t i = 0; i < scenario.session.size() && r.diedDuring.empty(); ++i) {
      const SessionAct& step = scenario.session[i];
      const auto exchange = client.exchange(step.act, *agent, deadline);
      if (!exchange.reply) {
        r.diedDuring = step.name + (exchange.agentDied ? " awaiting its reply" : ", no reply");
        break;
      }
      r.before[i] = exchange.reply;
      // The operator takes the task before the teacher goes on, so that whether a crash finds
      // it taken depends on the crash point only, not on the agent's 100 ms polling.
      const auto isOurs = [](const std::string& line) { return isTaskLine(line, kSessionTask); };
      if (step.isCommand() && !agent->waitForLine(isOurs, deadline)) {
        r.diedDuring = step.name + " awaiting its task";
      }
    }
  }
  if (r.diedDuring.empty()) {
    if (injection.mode != CrashMode::Count) {
      r.problems.push_back("the session ended without reaching the crash point");
    }
    if (!agent->stop(deadline)) {
      r.problems.push_back("the agent did not stop on SIGTERM");
    }
  } else {
    agent->reap(deadline);
  }
  r.died = agent->killedBy(SIGKILL);
  r.firstExit = agent->exitDescription();
  addTaskNumbers(agent->output(), kSessionTask, r.sessionTaskNumbers);
  r.firstLog = box.log("first.log");
  if (!r.diedDuring.empty() && !r.died) {
    r.problems.push_back("the agent ended before the crash point (" + r.firstExit +
                         "): " + r.firstLog);
  }
}

void resendTheSession(const CrashScenario& scenario, const AgentSandbox& box, ChildProcess& agent,
                      SteadyTime deadline, CrashRunResult& r) {
  TeacherClient client(scenario.teacher, scenario.agent, box.inbox(), box.outbox());
  const auto check = [&] {
    return client
        .exchange(client.request(Performative::Query, FilterRequest{kEverythingTaught}), agent,
                  deadline)
        .reply;
  };
  r.atRestart = check();
  r.taughtAtRestart = box.taughtActIds();
  for (std::size_t i = 0; i < scenario.session.size(); ++i) {
    r.after[i] = client.exchange(scenario.session[i].act, agent, deadline).reply;
    if (!r.after[i]) {
      r.problems.push_back("no reply to " + scenario.session[i].name + " after the restart");
    }
  }
  // Tasks are taken in order: once this one is, every task queued before it has been.
  const auto sentinel =
      client.exchange(client.request(Performative::Command, Task{"sentinel", {}}), agent, deadline);
  const auto isSentinel = [](const std::string& line) { return isTaskLine(line, "sentinel"); };
  if (!sentinel.reply || !agent.waitForLine(isSentinel, deadline)) {
    r.problems.push_back("the restarted agent never took the sentinel task");
  }
  r.final = check();
  if (!r.atRestart || !r.final) {
    r.problems.push_back("the restarted agent did not answer the check query");
  }
}

void restartAndResend(const CrashScenario& scenario, const AgentSandbox& box, CrashRunResult& r) {
  auto agent = box.startAgent({}, "restart.log");
  const SteadyTime deadline = deadlineIn(kPatience);
  r.after.assign(scenario.session.size(), std::nullopt);
  r.restarted = agent->waitForLine(isReadiness, deadline).has_value();
  if (r.restarted) {
    resendTheSession(scenario, box, *agent, deadline, r);
    if (!agent->stop(deadline) || agent->exitDescription() != "exited with 0") {
      r.problems.push_back("the restarted agent did not stop cleanly: " + agent->exitDescription());
    }
  } else {
    agent->reap(deadline);
  }
  addTaskNumbers(agent->output(), kSessionTask, r.sessionTaskNumbers);
  r.restartLog = box.log("restart.log");
  // The knowledge base and the act log warn on standard error; the agent repeats the journal's
  // damage on standard output.
  r.damageReports = linesWith(r.restartLog + agent->output(), "damaged");
  if (!r.restarted) {
    r.problems.push_back("the agent did not start again (" + agent->exitDescription() +
                         "): " + r.restartLog);
  }
}

void readTheFiles(const AgentSandbox& box, CrashRunResult& r) {
  std::optional<std::string> journalDamage, actLogDamage;
  r.taughtAtEnd = box.taughtActIds(&journalDamage);
  r.loggedAtEnd = box.loggedActIds(&actLogDamage);
  r.damageAtEnd = journalDamage ? journalDamage : actLogDamage;
  for (const auto& entry : fs::directory_iterator(box.stateDir())) {
    if (entry.path().filename().string().find(".damaged-") != std::string::npos) {
      r.keptAside.push_back(entry.path().filename().string());
    }
  }
}

}  // namespace

const char* toString(CrashMode mode) {
  switch (mode) {
    case CrashMode::Count:
      return "count";
    case CrashMode::BeforeSync:
      return "before-sync";
    case CrashMode::Torn:
      return "torn";
  }
  return "?";
}

CrashRunResult runCrashPoint(const CrashScenario& scenario, Injection injection) {
  const auto start = std::chrono::steady_clock::now();
  CrashRunResult r;
  r.injection = injection;
  const AgentSandbox box(scenario.agent, scenario.teacher);
  runUntilTheCrash(scenario, box, injection, r);
  if (injection.mode == CrashMode::Count) {
    r.points = readCrashPoints(countFileOf(box), box.dir());
    r.label = "crash-free run";
  } else {
    r.crashFile = killPoint(r.firstLog, box.dir());
    r.label = std::string(toString(injection.mode)) + " " + std::to_string(injection.at) + " (" +
              r.crashFile + ", " + (r.diedDuring.empty() ? "not reached" : r.diedDuring) + ")";
  }
  restartAndResend(scenario, box, r);
  readTheFiles(box, r);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace knowteam::test
