// Start-up of an agent from its configuration (issue 20): loadAgentConfig + Agent construction +
// the first cycle, for one agent of the example team (examples/teams/tidyup as alpha.yaml has it:
// the system clock, behaviours on threads, the plugin, the world model, dialogue with inbox and
// outbox and the team channel bound on free tcp ports of the loopback, no teammates) on a journal
// that holds the base program and a few lessons (Informs alice taught: KnowledgeBase::teach with
// the guarded text DialogueManager writes). Before each start the journal, its act log and task
// log are put back as they were, so every start replays the same records. Peers in the same run:
// the bare engine's construction on the same plans (PlanLoader + the same implementations +
// engine::Engine + its first iteration), and clingo's own cost of the same program (a Control
// that adds the base program and the lessons, grounds them in one step, sets the guards and
// solves once), the floor. Then the parts of a start, each on its own, and what starting again
// and again on one journal does to it (without putting it back).
//   build/bin/bench/agent_startup [OUTDIR] [REPETITIONS] [RESTARTS]
// REPETITIONS per case (default 25), RESTARTS on one journal (default 60).
#include <clingo.hh>

#include <cstdio>
#include <dlfcn.h>
#include <sstream>

#include "AgentBench.hpp"
#include "BenchTable.hpp"
#include "knowteam/agent/Agent.hpp"
#include "knowteam/agent/KnowledgeBehaviours.hpp"
#include "knowteam/agent/PluginLoader.hpp"
#include "knowteam/core/RecordFile.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/dialogue/DialogueManager.hpp"
#include "knowteam/dialogue/GuardedProgram.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"
#include "knowteam/engine/runtime/Engine.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/solvers/asp/AspCondition.hpp"

using namespace knowteam;
using namespace knowteam::bench::agentrt;
using nlohmann::json;

namespace {

std::string readFile(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double msSince(SteadyClock::time_point t) {
  return nsSince(t) / 1e6;
}

// What alice taught alpha: where things belong, where one is, a rule.
const std::vector<std::string> kLessons = {"belongs(cup1, kitchen).", "belongs(cup2, kitchen).",
                                           "belongs(book1, office).", "at(book1, hall).",
                                           "heavy(book1). twoHands(T) :- heavy(T), thing(T)."};

struct Taught {
  kb::Lesson lesson;
  std::string text;
};

std::vector<Taught> lessons() {
  std::vector<Taught> out;
  const AgentId alice = AgentId::fromName("alice");
  for (std::size_t k = 0; k < kLessons.size(); ++k) {
    Taught t;
    const std::uint64_t act = 1000 + k;
    t.lesson.guard = dialogue::informGuard(k + 1, alice, act);
    t.lesson.section = "inform_" + alice.toString() + "_" + std::to_string(act);
    t.lesson.origin = "inform " + std::to_string(act) + " from alice";
    t.lesson.text = dialogue::guardProgram(kLessons[k], t.lesson.guard, t.lesson.origin).text;
    t.lesson.note = [act](const kb::LessonOutcome&) {
      return json{{"sender", "alice"}, {"act", act}, {"accepted", true}}.dump();
    };
    t.text = t.lesson.text;
    out.push_back(std::move(t));
  }
  return out;
}

// The journal and the files next to it (act log, task log).
std::vector<fs::path> stateFiles(const fs::path& journal) {
  return {journal, journal.string() + ".acts", journal.string() + ".tasks"};
}

void copyState(const fs::path& from, const fs::path& to) {
  const auto src = stateFiles(from), dst = stateFiles(to);
  for (std::size_t i = 0; i < src.size(); ++i) {
    std::error_code ec;
    fs::remove(dst[i], ec);
    if (fs::exists(src[i])) {
      fs::copy_file(src[i], dst[i]);
    }
  }
}

std::size_t journalRecords(const fs::path& journal) {
  std::ifstream in(journal);
  std::size_t lines = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++lines;
  }
  return lines > 0 ? lines - 1 : 0;  // the first line is the header
}

struct Stats {
  std::vector<double> ms;
  double median() const { return bench::agentrt::median(ms); }
  double p99() const { return percentile(ms, 0.99); }
  json toJson() const {
    return {{"samples", ms.size()},
            {"median_ms", median()},
            {"p99_ms", p99()},
            {"min_ms", percentile(ms, 0.0)},
            {"max_ms", percentile(ms, 1.0)}};
  }
};

// The bare engine's implementations (as bench/agent_step.cpp and libs/agent/src/AgentEngine.cpp).
engine::ImplementationRegistry bareRegistry(const engine::model::Model& model,
                                            kb::KnowledgeBase& knowledge) {
  auto registry = engine::ImplementationRegistry::withStandardLibrary();
  agent::KnowledgeServices services;
  services.knowledge = &knowledge;
  agent::registerKnowledgeBehaviours(registry, services);
  registerStandIns(registry);
  solvers::asp::registerAspConditions(registry, model, knowledge);
  const auto* holds = registry.findCondition({"AlwaysTrue"});
  for (const auto* c : model.conditions()) {
    if ((c->pluginName == "CSP" || c->pluginName == "Simple") &&
        registry.findCondition({c->name, std::to_string(c->id)}) == nullptr) {
      registry.addCondition(std::to_string(c->id), *holds);
    }
  }
  return registry;
}

engine::EngineOptions bareOptions() {
  engine::EngineOptions o;
  o.agent = AgentId::fromName("alpha");
  o.agentName = "alpha";
  o.masterPlan = "Tidy";
  o.capabilities = {{"arm", "yes"}};
  o.threading = engine::BehaviourThreading::Threads;  // as the agent (the example's default)
  return o;
}

}  // namespace

int runAll(int argc, char** argv) {
  const fs::path outDir = bench::outputDir(argc, argv);
  const int repetitions = argc > 2 ? std::stoi(argv[2]) : 25;
  const int restarts = argc > 3 ? std::stoi(argv[3]) : 60;
  TempDir dir("knowteam-agent-startup");
  const fs::path pristine = dir.path() / "pristine/alpha.journal";
  const fs::path journal = dir.path() / "state/alpha.journal";
  const fs::path program = exampleDir() / "kb/tidy.lp";
  const auto taught = lessons();

  ConfigOptions options;
  options.journal = journal;
  options.network = true;
  options.logLevel = "warn";
  const fs::path config = writeConfig(dir.path() / "alpha.yaml", options);

  // The journal: alpha's first start, then alice's lessons.
  {
    agent::Agent a(agent::loadAgentConfig(config));
    for (const auto& t : taught) {
      if (!a.knowledge().teach(t.lesson).accepted) {
        std::fprintf(stderr, "a lesson was refused\n");
        return 1;
      }
    }
  }
  fs::create_directories(pristine.parent_path());
  copyState(journal, pristine);
  const std::size_t pristineRecords = journalRecords(pristine);
  std::printf("journal: %zu records, %ju bytes, %zu lessons\n", pristineRecords,
              static_cast<std::uintmax_t>(fs::file_size(pristine)), taught.size());

  // ---- the agent's start, and the peers, repetitions interleaved ------------------------------
  Stats total, load, construct, first, teardown, bareTotal, bareCtor, clingoFloor;
  std::size_t lessonsInForce = 0;
  double coldMs = 0;
  for (int r = 0; r <= repetitions; ++r) {  // r == 0: the first (cold) start, reported apart
    copyState(pristine, journal);
    const auto t0 = SteadyClock::now();
    auto cfg = agent::loadAgentConfig(config);
    const auto t1 = SteadyClock::now();
    auto a = std::make_unique<agent::Agent>(std::move(cfg));
    const auto t2 = SteadyClock::now();
    a->step();
    const auto t3 = SteadyClock::now();
    lessonsInForce = a->knowledge().lessons().size();
    const auto t4 = SteadyClock::now();
    a.reset();
    const double downMs = msSince(t4);
    const double startMs = std::chrono::duration<double, std::milli>(t3 - t0).count();
    if (r == 0) {
      coldMs = startMs;
    } else {
      total.ms.push_back(startMs);
      load.ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      construct.ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
      first.ms.push_back(std::chrono::duration<double, std::milli>(t3 - t2).count());
      teardown.ms.push_back(downMs);
    }

    // The bare engine on the same plans: plans loaded, implementations, Engine, first iteration
    // (its knowledge base, for the ASP condition, is made beforehand and not counted).
    {
      kb::KnowledgeBase knowledge;
      knowledge.add("base", {}, readFile(program), program.string());
      knowledge.ground("base");
      SimulatedClock clock;
      const auto b0 = SteadyClock::now();
      auto loaded = engine::io::PlanLoader().load({exampleDir() / "plans"});
      auto registry = bareRegistry(*loaded.model, knowledge);
      const auto b1 = SteadyClock::now();
      {
        engine::Engine e(*loaded.model, registry, clock, bareOptions());
        const auto b2 = SteadyClock::now();
        e.step();
        if (r > 0) {
          bareTotal.ms.push_back(msSince(b0));
          bareCtor.ms.push_back(std::chrono::duration<double, std::milli>(b2 - b1).count());
        }
      }
    }

    // clingo's floor: the same program, grounded in one step, solved once.
    {
      const auto c0 = SteadyClock::now();
      Clingo::Control control;
      control.add("base", {}, readFile(program).c_str());
      std::vector<Clingo::Part> parts{{"base", {}}};
      for (const auto& t : taught) {
        control.add(t.lesson.section.c_str(), {}, t.text.c_str());
        parts.emplace_back(t.lesson.section.c_str(), Clingo::SymbolSpan{});
      }
      control.ground(parts);
      for (const auto& t : taught) {
        control.assign_external(t.lesson.guard, Clingo::TruthValue::True);
      }
      auto handle = control.solve();
      std::size_t atoms = 0;
      for (const auto& m : handle) {
        atoms = m.symbols(Clingo::ShowType::Shown).size();
        break;
      }
      handle.get();
      if (r > 0) {
        clingoFloor.ms.push_back(msSince(c0));
      }
      if (atoms == 0) {
        std::fprintf(stderr, "clingo found no model\n");
        return 1;
      }
    }
  }
  if (lessonsInForce != taught.size()) {
    std::fprintf(stderr, "the agent has %zu lessons in force, not %zu\n", lessonsInForce,
                 taught.size());
    return 1;
  }

  // ---- the parts of a start, each on its own ----------------------------------------------
  Stats partKb, partPlans, partDlopen, partDlclose, partTrial, partEngine, partEngineNoSync;
  {
    const auto cfg = agent::loadAgentConfig(config);
    for (int r = 0; r < repetitions; ++r) {
      copyState(pristine, journal);
      auto t = SteadyClock::now();
      {
        kb::KnowledgeBaseOptions ko;
        ko.journal = journal;
        kb::KnowledgeBase knowledge(ko);  // replays the journal (base, lessons, queries)
        partKb.ms.push_back(msSince(t));

        t = SteadyClock::now();
        auto loaded = engine::io::PlanLoader().load({exampleDir() / "plans"});
        partPlans.ms.push_back(msSince(t));

        t = SteadyClock::now();
        void* handle = ::dlopen(pluginFile().c_str(), RTLD_NOW | RTLD_LOCAL);
        if (handle == nullptr) {
          std::fprintf(stderr, "dlopen: %s\n", ::dlerror());
          return 1;
        }
        partDlopen.ms.push_back(msSince(t));
        t = SteadyClock::now();
        ::dlclose(handle);
        partDlclose.ms.push_back(msSince(t));

        // The check for missing implementations builds a trial engine (every condition made once:
        // the ASP condition registers and unregisters its query, two journal records), then the
        // agent builds its engine. Here on the journaled knowledge base, as the agent does.
        auto registry = bareRegistry(*loaded.model, knowledge);
        t = SteadyClock::now();
        const auto missing = agent::missingImplementations(*loaded.model, registry, bareOptions());
        partTrial.ms.push_back(msSince(t));
        SimulatedClock clock;
        t = SteadyClock::now();
        {
          engine::Engine e(*loaded.model, registry, clock, bareOptions());
          partEngine.ms.push_back(msSince(t));
        }
        // The same engine on a knowledge base whose journal is not synced: what the fdatasync of
        // the ASP condition's `extend` record costs.
        {
          copyState(pristine, journal.string() + ".nosync");
          kb::KnowledgeBaseOptions no;
          no.journal = journal.string() + ".nosync";
          no.syncJournal = false;
          kb::KnowledgeBase unsynced(no);
          auto unsyncedRegistry = bareRegistry(*loaded.model, unsynced);
          t = SteadyClock::now();
          engine::Engine e(*loaded.model, unsyncedRegistry, clock, bareOptions());
          partEngineNoSync.ms.push_back(msSince(t));
        }
        if (!missing.empty()) {
          std::fprintf(stderr, "missing: %s\n", missing.front().c_str());
          return 1;
        }
      }
    }
  }

  // One synced record of the size of the ASP condition's `extend` record, in the same folder: what
  // each of the records a start and a stop append costs in fdatasync.
  Stats syncedRecord;
  {
    const fs::path file = dir.path() / "state/sync-probe";
    RecordFile probe(file, "probe 1", RecordFileContents{}, true);
    const std::string payload(250, 'x');
    for (int r = 0; r < 4 * repetitions; ++r) {
      const auto t = SteadyClock::now();
      probe.append(payload);
      syncedRecord.ms.push_back(msSince(t));
    }
  }

  // ---- starting again and again on one journal, without putting it back ---------------------
  copyState(pristine, journal);
  json restartsJson = json::array();
  std::vector<double> restartMs;
  for (int r = 1; r <= restarts; ++r) {
    const auto t0 = SteadyClock::now();
    {
      agent::Agent a(agent::loadAgentConfig(config));
      a.step();
      restartMs.push_back(msSince(t0));
    }
    if (r % 10 == 0 || r == restarts) {
      const std::vector<double> decade(
          restartMs.end() - std::min<std::size_t>(10, restartMs.size()), restartMs.end());
      restartsJson.push_back({{"starts", r},
                              {"median_ms_of_last_10", median(decade)},
                              {"journal_records", journalRecords(journal)},
                              {"journal_bytes", fs::file_size(journal)}});
    }
  }
  // The knowledge base alone on the journal those starts left, against the pristine one.
  Stats grownKb;
  fs::create_directories(dir.path() / "grown");
  copyState(journal, dir.path() / "grown/alpha.journal");
  for (int r = 0; r < repetitions; ++r) {
    fs::create_directories(dir.path() / "grown-copy");
    copyState(dir.path() / "grown/alpha.journal", dir.path() / "grown-copy/alpha.journal");
    kb::KnowledgeBaseOptions ko;
    ko.journal = dir.path() / "grown-copy/alpha.journal";
    const auto t = SteadyClock::now();
    kb::KnowledgeBase knowledge(ko);
    grownKb.ms.push_back(msSince(t));
  }
  const std::size_t recordsAfter = journalRecords(journal);
  const double recordsPerStart =
      static_cast<double>(recordsAfter - pristineRecords) / static_cast<double>(restarts);

  // A table in ms (a start takes milliseconds), written as build/bench/agent_startup.json.
  json cases = json::array();
  std::printf("%-46s %10s %-34s %10s %7s\n", "case", "ms", "peer", "peer ms", "ratio");
  const auto row = [&](const std::string& name, double ms, const std::string& peer = "",
                       double peerMs = 0) {
    if (peer.empty()) {
      std::printf("%-46s %10.2f %-34s %10s %7s\n", name.c_str(), ms, "-", "-", "-");
    } else {
      std::printf("%-46s %10.2f %-34s %10.2f %7.2f\n", name.c_str(), ms, peer.c_str(), peerMs,
                  ms / peerMs);
    }
    cases.push_back({{"name", name},
                     {"ms", ms},
                     {"peer", peer},
                     {"peer_ms", peerMs},
                     {"ratio", peer.empty() ? 0.0 : ms / peerMs}});
  };
  row("agent start (config+Agent+1st cycle), median", total.median(),
      "bare engine (plans+Engine+1st), med", bareTotal.median());
  row("agent start, p99", total.p99(), "bare engine, p99", bareTotal.p99());
  row("agent start, median", total.median(), "clingo: ground+solve, median", clingoFloor.median());
  row("agent start, p99", total.p99(), "clingo: ground+solve, p99", clingoFloor.p99());
  row("agent start, the first in the process (cold)", coldMs);
  row("  loadAgentConfig, median", load.median());
  row("  Agent construction, median", construct.median());
  row("  first cycle (binds sockets, threads), median", first.median());
  row("  (after) Agent destruction, median", teardown.median());
  row("part: KnowledgeBase on the journal, median", partKb.median());
  row("part: PlanLoader (the plans), median", partPlans.median());
  row("part: dlopen the plugin (RTLD_NOW), median", partDlopen.median());
  row("part: dlclose the plugin, median", partDlclose.median());
  row("part: missingImplementations (trial engine)", partTrial.median());
  row("part: engine::Engine constructor, median", partEngine.median());
  row("part: Engine constructor, journal not synced", partEngineNoSync.median());
  row("bare engine: Engine constructor alone, median", bareCtor.median());
  row("one synced 250-byte journal record, median", syncedRecord.median());
  row("one synced 250-byte journal record, p99", syncedRecord.p99());
  const auto firstTen = std::vector<double>(
      restartMs.begin(), restartMs.begin() + std::min<std::size_t>(10, restartMs.size()));
  const auto lastTen = std::vector<double>(
      restartMs.end() - std::min<std::size_t>(10, restartMs.size()), restartMs.end());
  row("starts " + std::to_string(restarts - 9) + "-" + std::to_string(restarts) +
          " on one journal, median",
      median(lastTen), "starts 1-10 on it, median", median(firstTen));
  row("KnowledgeBase on the journal after them, med.", grownKb.median(),
      "on the first journal, median", partKb.median());
  std::filesystem::create_directories(outDir);
  std::ofstream(outDir / "agent_startup.json")
      << json{{"benchmark", "agent_startup"}, {"unit", "ms"}, {"cases", cases}}.dump(2) << "\n";
  std::printf("results written to %s\n", (outDir / "agent_startup.json").c_str());
  std::printf("journal: %.2f records appended per start and stop (%zu -> %zu over %d starts)\n",
              recordsPerStart, pristineRecords, recordsAfter, restarts);

  json details = {{"repetitions", repetitions},
                  {"lessons", taught.size()},
                  {"journal_records", pristineRecords},
                  {"agent_start", total.toJson()},
                  {"agent_start_cold_ms", coldMs},
                  {"load_config", load.toJson()},
                  {"construct", construct.toJson()},
                  {"first_cycle", first.toJson()},
                  {"teardown", teardown.toJson()},
                  {"bare_engine_start", bareTotal.toJson()},
                  {"bare_engine_ctor", bareCtor.toJson()},
                  {"clingo_floor", clingoFloor.toJson()},
                  {"part_kb_journal", partKb.toJson()},
                  {"part_plan_loader", partPlans.toJson()},
                  {"part_dlopen", partDlopen.toJson()},
                  {"part_dlclose", partDlclose.toJson()},
                  {"part_missing_implementations", partTrial.toJson()},
                  {"part_engine_ctor", partEngine.toJson()},
                  {"part_engine_ctor_journal_not_synced", partEngineNoSync.toJson()},
                  {"synced_record", syncedRecord.toJson()},
                  {"restarts", restartsJson},
                  {"kb_on_grown_journal", grownKb.toJson()},
                  {"journal_records_per_start", recordsPerStart},
                  {"ratio_bare_engine", total.median() / bareTotal.median()},
                  {"ratio_clingo_floor", total.median() / clingoFloor.median()}};
  std::ofstream(outDir / "agent_startup.details.json") << details.dump(2) << "\n";
  std::printf("details written to %s\n", (outDir / "agent_startup.details.json").c_str());
  return 0;
}

// Every path out of runAll() unwinds, so the temporary folder is removed.
int main(int argc, char** argv) {
  try {
    return runAll(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "agent_startup: %s\n", e.what());
    return 1;
  }
}
