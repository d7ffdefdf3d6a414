// Teaching a knowledge base at runtime (issue 19): Inform throughput and latency, end to end and
// in-process, at L live Informs; restart time on the journal; and the cost of order independence
// (KnowledgeBase::teach keeps the models equal to grounding the whole live program in one step)
// against what the old code did per Inform on a raw clingo Control (a section of its own,
// grounded alone, its guard set, one model), with clingo's floors measured in the same run:
// a fresh Control grounding the live program in one step, a synced record, sealing an act.
//   build/bin/bench/kb_teach [OUTDIR] [INFORMS|--quick] [SIZES] [SECONDS] [RESEND_MS]
// INFORMS: measured Informs per run at most (default 300), fewer once SECONDS (default 8) have
// passed, but at least 15 (--quick: 60, 3 s, 10); SIZES: live Informs to fill the knowledge base
// to, comma-separated (default 1000,10000); RESEND_MS: how often a teacher resends an Inform
// until the reply arrives (default 200, as `knowteam teach`). The fill is written as the journal an
// agent would have (bench/KbTeach.hpp) and is not measured. Files go to a temporary folder on
// the disk of the system's temp directory, removed at the end.
// Goals: Inform throughput and p99 latency from 1 and from 10 teachers no worse than 2x between
// 1,000 and 10,000 live Informs; restart at 10,000 taught Informs under 2 s.
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "BenchTable.hpp"
#include "KbTeach.hpp"
#include "knowteam/core/SystemClock.hpp"
#include "knowteam/dialogue/Sealer.hpp"

using namespace knowteam;
using namespace knowteam::bench::teach;
using dialogue::Identity;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// ---- the old way: one section per Inform on a raw clingo Control ------------------------------

std::size_t solveOnce(Clingo::Control& control, std::vector<Clingo::Symbol>& model) {
  auto handle = control.solve();
  bool found = false;
  for (const auto& m : handle) {
    model = m.symbols(Clingo::ShowType::Shown);
    found = true;
    break;
  }
  handle.get();
  return found ? model.size() : 0;
}

// What DialogueManager did per Inform before issue 19: add the guarded text in a section of its
// own, ground only that section, set its guard true, solve for one model. No re-grounding and no
// dependency analysis, so a rule grounded earlier never sees what is taught later.
// `guarded` false: the same with the rules as taught, without their guards (not revocable), to
// show what the guards, one external per Inform, cost clingo in every step.
class OneSectionPerInform {
 public:
  OneSectionPerInform(const std::vector<TaughtInform>& fill, bool guarded) : guarded_(guarded) {
    control_.add("base", {}, baseProgram().c_str());
    std::vector<Clingo::Part> parts{{"base", {}}};
    for (const auto& f : fill) {
      control_.add(f.section.c_str(), {}, text(f).c_str());
      parts.emplace_back(f.section.c_str(), Clingo::SymbolSpan{});
    }
    control_.ground(parts);  // the same ground program as grounding them one by one
    for (const auto& f : fill) {
      assignGuard(f);
    }
    solveOnce(control_, model_);
  }

  // Returns the ms spent adding and grounding, and solving; throws if there is no model.
  std::pair<double, double> teach(const TaughtInform& t) {
    const auto t0 = std::chrono::steady_clock::now();
    control_.add(t.section.c_str(), {}, text(t).c_str());
    control_.ground({{t.section.c_str(), {}}});
    assignGuard(t);
    const double groundMs = msSince(t0);
    const auto t1 = std::chrono::steady_clock::now();
    if (solveOnce(control_, model_) == 0) {
      throw std::runtime_error("the raw peer found no model after " + t.origin);
    }
    return {groundMs, msSince(t1)};
  }
  const std::vector<Clingo::Symbol>& model() const { return model_; }

 private:
  const std::string& text(const TaughtInform& t) const { return guarded_ ? t.text : t.rules; }
  void assignGuard(const TaughtInform& t) {
    if (guarded_) {
      control_.assign_external(t.guard, Clingo::TruthValue::True);
    }
  }

  bool guarded_;
  Clingo::Control control_;
  std::vector<Clingo::Symbol> model_;
};

Run teachRaw(const std::vector<TaughtInform>& fill, const std::vector<TaughtInform>& informs,
             const Pace& pace, bool guarded = true) {
  OneSectionPerInform peer(fill, guarded);
  Run run;
  const auto start = Clock::now();
  const auto paced = pace.restarted();
  for (std::size_t k = 0; k < informs.size() && paced.more(k); ++k) {
    const auto t0 = Clock::now();
    const auto [groundMs, solveMs] = peer.teach(informs[k]);
    run.ms.push_back(msSince(t0));
    run.groundMs += groundMs;
    run.solveMs += solveMs;
  }
  run.seconds = msSince(start) / 1e3;
  run.groundMs /= static_cast<double>(run.ms.size());
  run.solveMs /= static_cast<double>(run.ms.size());
  run.groundCalls = run.ms.size();
  run.missed = missedGraspable(peer.model());
  return run;
}

// clingo's floor for an Inform that must be grounded with the whole live program: a fresh
// Control that adds the live program, grounds it in one step and sets the guards; then one
// solve; then freeing the Control it replaces.
struct OneStepFloor {
  double groundMs = 0;
  double solveMs = 0;
  double freeMs = 0;
};

// Counts what the grounder puts out, as the knowledge base's GroundBudget does on every Control.
class CountingObserver : public Clingo::GroundProgramObserver {
 public:
  void rule(bool, Clingo::AtomSpan, Clingo::LiteralSpan) override { ++count_; }
  void weight_rule(bool, Clingo::AtomSpan, Clingo::weight_t, Clingo::WeightedLiteralSpan) override {
    ++count_;
  }
  void output_atom(Clingo::Symbol, Clingo::atom_t) override { ++count_; }

 private:
  std::uint64_t count_ = 0;
};

OneStepFloor oneStepFloor(const std::vector<TaughtInform>& fill, int repetitions, bool observed) {
  std::vector<double> ground, solve, freed;
  std::vector<Clingo::Symbol> model;
  CountingObserver observer;
  for (int r = 0; r < repetitions; ++r) {
    const auto t0 = Clock::now();
    auto control = std::make_unique<Clingo::Control>();
    if (observed) {
      control->register_observer(observer);
    }
    control->add("base", {}, baseProgram().c_str());
    std::vector<Clingo::Part> parts{{"base", {}}};
    for (const auto& f : fill) {
      control->add(f.section.c_str(), {}, f.text.c_str());
      parts.emplace_back(f.section.c_str(), Clingo::SymbolSpan{});
    }
    control->ground(parts);
    for (const auto& f : fill) {
      control->assign_external(f.guard, Clingo::TruthValue::True);
    }
    ground.push_back(msSince(t0));
    const auto t1 = Clock::now();
    solveOnce(*control, model);
    solve.push_back(msSince(t1));
    const auto t2 = Clock::now();
    control.reset();
    freed.push_back(msSince(t2));
  }
  return {median(ground), median(solve), median(freed)};
}

// ---- the knowledge base in-process ---------------------------------------------------------

kb::KnowledgeBaseOptions journalOptions(const fs::path& journal, bool sync) {
  kb::KnowledgeBaseOptions o;
  o.journal = journal;
  o.syncJournal = sync;
  return o;
}

kb::Lesson lessonOf(const TaughtInform& t) {
  kb::Lesson lesson;
  lesson.section = t.section;
  lesson.guard = t.guard;
  lesson.text = t.text;
  lesson.origin = t.origin;
  lesson.budget = dialogue::DialogueManagerOptions{}.inform;
  lesson.note = [note = t.note](const kb::LessonOutcome&) { return note; };
  return lesson;
}

// KnowledgeBase::teach on the Informs as DialogueManager would make them, the journal written
// but not synced: the cost of order independence, to compare with the raw peer.
Run teachInProcess(const fs::path& journal, const std::vector<TaughtInform>& informs,
                   const Pace& pace) {
  kb::KnowledgeBase kb(journalOptions(journal, false));
  kb.solve(1);
  const auto before = kb.statistics();
  Run run;
  const auto start = Clock::now();
  const auto paced = pace.restarted();
  for (std::size_t k = 0; k < informs.size() && paced.more(k); ++k) {
    const auto& t = informs[k];
    const auto lesson = lessonOf(t);
    const auto t0 = Clock::now();
    const auto outcome = kb.teach(lesson);
    run.ms.push_back(msSince(t0));
    if (!outcome.accepted) {
      throw std::runtime_error(t.origin + " refused: " + outcome.reason);
    }
  }
  run.seconds = msSince(start) / 1e3;
  addStatistics(run, before, kb.statistics());
  run.missed = missedGraspable(kb.solve(1).models.at(0).symbols);
  return run;
}

dialogue::Peer peerOf(const Identity& identity) {
  return dialogue::Peer{identity.id, identity.name, identity.keys.publicKey,
                        dialogue::PeerRole::Human};
}

dialogue::AccessPolicy policyOf(const std::vector<Identity>& teachers) {
  dialogue::AccessPolicy policy;
  for (const auto& t : teachers) {
    policy.teachers.insert(t.id);
  }
  return policy;
}

dialogue::SpeechAct informAct(const Identity& from, AgentId to, std::uint64_t id,
                              std::string rules) {
  dialogue::SpeechAct act;
  act.id = id;
  act.sender = from.id;
  act.receivers = {to};
  act.performative = dialogue::Performative::Inform;
  act.timeNs = dialogue::wallClockNs();
  act.content = dialogue::Program{std::move(rules), false};
  return act;
}

// DialogueManager::handle with the journal synced: the agent's work on an Inform without the
// transport, the sealing and the act log.
Run handleInProcess(const fs::path& journal, const Identity& agent,
                    const std::vector<Identity>& teachers, Workload w, const Pace& pace) {
  kb::KnowledgeBase kb(journalOptions(journal, true));
  SystemClock clock;
  dialogue::TaskQueue tasks;
  dialogue::DialogueManager manager(agent.id, kb, policyOf(teachers), tasks, clock);
  const auto before = kb.statistics();
  Run run;
  const auto start = Clock::now();
  const auto paced = pace.restarted();
  for (std::size_t k = 0; paced.more(k); ++k) {
    const auto& from = teachers[k % teachers.size()];
    const auto act = informAct(from, agent.id, 3'000'000 + k, measuredRules(w, k));
    const auto t0 = Clock::now();
    const auto reply = manager.handle(act, peerOf(from));
    run.ms.push_back(msSince(t0));
    const auto* status = std::get_if<dialogue::Status>(&reply.content);
    if (status == nullptr || !status->accepted) {
      throw std::runtime_error("Inform refused: " + (status ? status->reason : "no status"));
    }
  }
  run.seconds = msSince(start) / 1e3;
  addStatistics(run, before, kb.statistics());
  run.missed = missedGraspable(kb.solve(1).models.at(0).symbols);
  return run;
}

// ---- restart ---------------------------------------------------------------------------------

// Opening the knowledge base on `journal` and constructing the DialogueManager, until it has
// answered a Query for a fact taught first; and of that, opening the knowledge base alone.
std::pair<double, double> restartMs(const fs::path& journal, const Identity& agent,
                                    const std::vector<Identity>& teachers, std::size_t lessons) {
  const auto start = Clock::now();
  kb::KnowledgeBase kb(journalOptions(journal, true));
  const double openMs = msSince(start);
  SystemClock clock;
  dialogue::TaskQueue tasks;
  dialogue::DialogueManager manager(agent.id, kb, policyOf(teachers), tasks, clock);
  dialogue::SpeechAct query = informAct(teachers[0], agent.id, 4'000'000, "");
  query.performative = dialogue::Performative::Query;
  query.content = dialogue::FilterRequest{"graspable(c0)"};
  const auto reply = manager.handle(query, peerOf(teachers[0]));
  const double ms = msSince(start);
  const auto* answer = std::get_if<dialogue::Answer>(&reply.content);
  if (answer == nullptr || answer->inAll != std::vector<std::string>{"graspable(c0)"} ||
      manager.taught().size() != lessons || kb.journalDamage()) {
    throw std::runtime_error("the restarted agent does not hold what the journal " +
                             journal.string() + " taught it");
  }
  return {ms, openMs};
}

// ---- what every Inform pays besides the knowledge base ---------------------------------------

// One synced record of the size of a teach record (the journal and the act log each write one
// per Inform).
double syncedRecordMs(const fs::path& dir, std::size_t bytes) {
  RecordFile file(dir / "sync-floor.records", "knowteam-bench-sync 1", RecordFileContents{}, true);
  const std::string payload(bytes, 'x');
  std::vector<double> ms;
  for (int i = 0; i < 100; ++i) {
    const auto t0 = Clock::now();
    file.append(payload, true);
    ms.push_back(msSince(t0));
  }
  return median(ms);
}

// Sealing an Inform for its receiver and opening it there (twice per Inform: the act, its reply).
double sealAndOpenMs(const Identity& from, const Identity& to) {
  const auto act = informAct(from, to.id, 5'000'000, measuredRules(Workload::Read, 1));
  std::vector<double> ms;
  for (int i = 0; i < 500; ++i) {
    const auto t0 = Clock::now();
    capnp::MallocMessageBuilder message;
    dialogue::seal(act, from, to.keys.publicKey, message);
    const auto opened = dialogue::open(message.getRoot<dialogue::schema::SealedAct>(), to);
    ms.push_back(msSince(t0));
    if (opened.act.id != act.id) {
      throw std::runtime_error("sealing: the act did not come back");
    }
  }
  return median(ms);
}

// ---- the run ---------------------------------------------------------------------------------

struct Row {
  Workload w;
  std::size_t live;
  std::string variant;
  std::size_t teachers;  // 0: in-process
  Run run;
};

struct Restart {
  double fillSeconds = 0;
  double openMs = 0;
  double kbOpenMs = 0;  // of openMs: opening the knowledge base alone
  std::uintmax_t bytes = 0;
  double compactMs = 0;
  double compactedOpenMs = 0;
  std::uintmax_t compactedBytes = 0;
};

const char* const kRaw = "raw clingo, section per Inform (old)";
const char* const kUnguarded = "same, without guards (not revocable)";
const char* const kTeach = "KnowledgeBase::teach, journal unsynced";
const char* const kHandle = "DialogueManager::handle, synced";
const char* const kNetwork = "end to end";

class TeachBench {
 public:
  TeachBench(const Pace& pace, std::chrono::milliseconds resend, fs::path dir)
      : pace_(pace), resend_(resend), dir_(std::move(dir)) {
    agent_ = Identity::generate("robot");
    for (int t = 0; t < 10; ++t) {
      teachers_.push_back(Identity::generate("teacher" + std::to_string(t)));
    }
  }

  void measure(std::size_t live) {
    const auto t0 = Clock::now();
    const auto fill = fillInforms(live, teachers_);
    const fs::path filled = dir_ / ("filled-" + std::to_string(live) + ".journal");
    writeJournal(filled, fill);
    restarts_[live].fillSeconds = msSince(t0) / 1e3;
    measureRestart(live, filled);
    floors_[live] = oneStepFloor(fill, 5, false);
    observedFloors_[live] = oneStepFloor(fill, 3, true);
    progress("L=%zu: filled, restarted, one-step floor %.1f ms", live, floors_[live].groundMs);
    for (const auto w : {Workload::Unread, Workload::Read}) {
      measureWorkload(w, live, fill, filled);
    }
  }

  void measureFixedCosts() {
    syncMs_ = syncedRecordMs(dir_, 600);
    sealMs_ = sealAndOpenMs(teachers_[0], agent_);
  }

  void print() const;
  void report(const fs::path& outDir) const;

 private:
  template <typename... Args>
  static void progress(const char* format, Args... args) {
    std::fprintf(stderr, "kb_teach: ");
    std::fprintf(stderr, format, args...);
    std::fprintf(stderr, "\n");
  }

  fs::path copyOf(const fs::path& journal, const std::string& name) const {
    const fs::path dir = dir_ / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy_file(journal, dir / "agent.journal");
    return dir / "agent.journal";
  }

  void measureRestart(std::size_t live, const fs::path& filled);
  void measureWorkload(Workload w, std::size_t live, const std::vector<TaughtInform>& fill,
                       const fs::path& filled);
  std::vector<TaughtInform> measuredInforms(Workload w, std::size_t live) const {
    std::vector<TaughtInform> out;
    for (std::size_t k = 0; k < pace_.most; ++k) {
      out.push_back(asTaught(measuredRules(w, k), live + 1 + k, teachers_[k % teachers_.size()],
                             2'000'000 + k));
    }
    return out;
  }
  void add(Workload w, std::size_t live, const std::string& variant, std::size_t teachers,
           Run run) {
    progress("L=%zu %s, %s%s: %.0f Informs/s, p50 %.2f ms, p99 %.2f ms", live, tag(w),
             variant.c_str(),
             teachers ? (", " + std::to_string(teachers) + " teacher(s)").c_str() : "",
             run.perSecond(), run.percentile(0.5), run.percentile(0.99));
    rows_.push_back({w, live, variant, teachers, std::move(run)});
  }
  const Row* find(Workload w, std::size_t live, const std::string& variant,
                  std::size_t teachers = 0) const {
    for (const auto& r : rows_) {
      if (r.w == w && r.live == live && r.variant == variant && r.teachers == teachers) {
        return &r;
      }
    }
    return nullptr;
  }
  void printRows() const;
  void printFloors() const;
  void addCases(bench::Table& table) const;
  void addGoals(bench::Table& table) const;
  void writeCsv(const fs::path& outDir) const;

  Pace pace_;
  std::chrono::milliseconds resend_;
  fs::path dir_;
  Identity agent_;
  std::vector<Identity> teachers_;
  std::vector<Row> rows_;
  std::map<std::size_t, Restart> restarts_;
  std::map<std::size_t, OneStepFloor> floors_;
  std::map<std::size_t, OneStepFloor> observedFloors_;  // with a GroundProgramObserver
  double syncMs_ = 0;
  double sealMs_ = 0;
};

void TeachBench::measureRestart(std::size_t live, const fs::path& filled) {
  auto& r = restarts_[live];
  r.bytes = fs::file_size(filled);
  std::vector<double> opened, kbOpened, compactedOpened;
  for (int i = 0; i < 3; ++i) {
    const auto [ms, kbMs] = restartMs(copyOf(filled, "restart"), agent_, teachers_, live);
    opened.push_back(ms);
    kbOpened.push_back(kbMs);
  }
  r.openMs = median(opened);
  r.kbOpenMs = median(kbOpened);
  const auto journal = copyOf(filled, "compacted");
  {
    kb::KnowledgeBase kb(journalOptions(journal, true));
    const auto t0 = Clock::now();
    kb.compact();
    r.compactMs = msSince(t0);
  }
  r.compactedBytes = fs::file_size(journal);
  for (int i = 0; i < 3; ++i) {
    compactedOpened.push_back(restartMs(journal, agent_, teachers_, live).first);
  }
  r.compactedOpenMs = median(compactedOpened);
}

void TeachBench::measureWorkload(Workload w, std::size_t live,
                                 const std::vector<TaughtInform>& fill, const fs::path& filled) {
  const auto informs = measuredInforms(w, live);
  add(w, live, kRaw, 0, teachRaw(fill, informs, pace_));
  add(w, live, kUnguarded, 0, teachRaw(fill, informs, pace_, false));
  add(w, live, kTeach, 0, teachInProcess(copyOf(filled, "teach"), informs, pace_));
  add(w, live, kHandle, 0, handleInProcess(copyOf(filled, "handle"), agent_, teachers_, w, pace_));
  for (const std::size_t t : {std::size_t{1}, std::size_t{10}}) {
    const auto journal = copyOf(filled, "network-" + std::to_string(t));
    add(w, live, kNetwork, t, teachOverNetwork(journal, agent_, teachers_, t, w, pace_, resend_));
  }
}

void TeachBench::printRows() const {
  std::printf("%-4s %6s %-41s %4s %9s %8s %8s %8s %7s %7s %6s %6s %6s\n", "", "L", "variant", "n",
              "Informs/s", "p50 ms", "p99 ms", "max ms", "ground", "solve", "1-step", "resent",
              "missed");
  for (const auto& r : rows_) {
    const std::string variant =
        r.teachers ? r.variant + ", " + std::to_string(r.teachers) + " teacher(s)" : r.variant;
    std::printf("(%s)  %6zu %-41s %4zu %9.1f %8.2f %8.2f %8.2f %7.2f %7.2f %6llu %6llu %6zu\n",
                tag(r.w), r.live, variant.c_str(), r.run.ms.size(), r.run.perSecond(),
                r.run.percentile(0.5), r.run.percentile(0.99), r.run.percentile(1), r.run.groundMs,
                r.run.solveMs, static_cast<unsigned long long>(r.run.oneStepGroundings),
                static_cast<unsigned long long>(r.run.resends), r.run.missed);
  }
  std::printf(
      "n: Informs measured; ground, solve: ms per Inform (the knowledge base's statistics; for the "
      "raw peers their own); 1-step: Informs grounded with the whole live program; resent: "
      "resends answered from the act log; missed: taught cups whose graspable/1 is missing\n");
}

void TeachBench::printFloors() const {
  for (const auto& [live, f] : floors_) {
    const auto& r = restarts_.at(live);
    std::printf(
        "L=%zu: fresh Control, add + ground in one step %.2f ms (%.2f ms with a ground program "
        "observer), solve %.2f ms, free %.2f ms\n",
        live, f.groundMs, observedFloors_.at(live).groundMs, f.solveMs, f.freeMs);
    std::printf(
        "L=%zu: restart %.0f ms (knowledge base open %.0f ms) on %.2f MB; compacted in %.0f ms: "
        "restart %.0f ms on %.2f MB; fill written in %.1f s\n",
        live, r.openMs, r.kbOpenMs, r.bytes / 1e6, r.compactMs, r.compactedOpenMs,
        r.compactedBytes / 1e6, r.fillSeconds);
  }
  std::printf(
      "every Inform also pays: a synced 600-byte record %.3f ms (journal, act log: two), "
      "seal + open of an act %.3f ms (the act, its reply: two)\n",
      syncMs_, sealMs_);
}

void TeachBench::print() const {
  std::printf(
      "kb_teach: per run %zu measured Informs, or as many as %.0f s allow but at least "
      "%zu, on L live Informs; teachers resend every %lld ms\n",
      pace_.most, pace_.seconds, pace_.least, static_cast<long long>(resend_.count()));
  printRows();
  printFloors();
}

void TeachBench::addCases(bench::Table& table) const {
  const auto ns = [](double ms) { return ms * 1e6; };
  for (const auto w : {Workload::Unread, Workload::Read}) {
    for (const auto& [live, oneStep] : floors_) {
      const std::string at = std::string("(") + tag(w) + ") L=" + std::to_string(live);
      const auto* raw = find(w, live, kRaw);
      const auto* teach = find(w, live, kTeach);
      table.add({at + " teach p50", "raw section per Inform p50", ns(teach->run.percentile(0.5)),
                 ns(raw->run.percentile(0.5))});
      table.add({at + " teach p50", "same, without guards p50", ns(teach->run.percentile(0.5)),
                 ns(find(w, live, kUnguarded)->run.percentile(0.5))});
      table.add({at + " teach p50", "fresh Control, one step+solve", ns(teach->run.percentile(0.5)),
                 ns(oneStep.groundMs + oneStep.solveMs)});
    }
  }
  for (const auto& [live, r] : restarts_) {
    table.add({"restart L=" + std::to_string(live), "", ns(r.openMs), 0});
    table.add({"restart L=" + std::to_string(live) + " compacted", "", ns(r.compactedOpenMs), 0});
  }
}

void TeachBench::addGoals(bench::Table& table) const {
  if (!floors_.contains(1000) || !floors_.contains(10000)) {
    return;
  }
  for (const auto w : {Workload::Unread, Workload::Read}) {
    for (const std::size_t t : {std::size_t{1}, std::size_t{10}}) {
      const auto& small = find(w, 1000, kNetwork, t)->run;
      const auto& large = find(w, 10000, kNetwork, t)->run;
      const std::string who = std::string("(") + tag(w) + ") " + std::to_string(t) + " teacher(s)";
      const double slower = small.perSecond() / large.perSecond();
      const double p99 = large.percentile(0.99) / small.percentile(0.99);
      table.goal(who + ": Informs/s at 1,000 / at 10,000 <= 2 (ratio)", slower <= 2, slower);
      table.goal(who + ": p99 at 10,000 / at 1,000 <= 2 (ratio)", p99 <= 2, p99);
    }
    const double kbFloor =
        w == Workload::Unread
            ? find(w, 10000, kRaw)->run.percentile(0.5) / find(w, 1000, kRaw)->run.percentile(0.5)
            : (floors_.at(10000).groundMs + floors_.at(10000).solveMs) /
                  (floors_.at(1000).groundMs + floors_.at(1000).solveMs);
    table.goal(std::string("  (") + tag(w) + ") clingo's floor " +
                   (w == Workload::Unread ? "(raw step + solve)" : "(one-step ground + solve)") +
                   " at 10,000 / 1,000 (ratio)",
               kbFloor <= 2, kbFloor);
  }
  const auto& r = restarts_.at(10000);
  table.goal("restart at 10,000 taught Informs < 2 s (s)", r.openMs < 2000, r.openMs / 1e3);
  table.goal("restart at 10,000, journal compacted < 2 s (s)", r.compactedOpenMs < 2000,
             r.compactedOpenMs / 1e3);
}

void TeachBench::writeCsv(const fs::path& outDir) const {
  std::ofstream csv(outDir / "kb_teach.csv");
  csv << "workload,live,variant,teachers,informs,seconds,informs_per_s,p50_ms,p99_ms,max_ms,"
         "ground_ms_per_inform,solve_ms_per_inform,ground_calls,one_step_groundings,resends,"
         "missed\n";
  for (const auto& r : rows_) {
    csv << tag(r.w) << "," << r.live << ",\"" << r.variant << "\"," << r.teachers << ","
        << r.run.ms.size() << "," << r.run.seconds << "," << r.run.perSecond() << ","
        << r.run.percentile(0.5) << "," << r.run.percentile(0.99) << "," << r.run.percentile(1)
        << "," << r.run.groundMs << "," << r.run.solveMs << "," << r.run.groundCalls << ","
        << r.run.oneStepGroundings << "," << r.run.resends << "," << r.run.missed << "\n";
  }
  std::printf("rows written to %s\n", (outDir / "kb_teach.csv").c_str());
}

void TeachBench::report(const fs::path& outDir) const {
  bench::Table table("kb_teach");
  addCases(table);
  addGoals(table);
  table.report(outDir);
  writeCsv(outDir);
}

std::vector<std::size_t> sizesFrom(const std::string& text) {
  std::vector<std::size_t> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    out.push_back(std::stoul(item));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const auto outDir = bench::outputDir(argc, argv);
  const bool quick = argc > 2 && std::string(argv[2]) == "--quick";
  Pace pace;
  if (quick) {
    pace = Pace{60, 10, 3};
  } else if (argc > 2) {
    pace.most = std::stoul(argv[2]);
  }
  if (argc > 4) {
    pace.seconds = std::stod(argv[4]);
  }
  // `knowteam teach` resends every 200 ms until the reply arrives.
  const std::chrono::milliseconds resend(argc > 5 ? std::stol(argv[5]) : 200);
  const auto sizes = sizesFrom(argc > 3 ? argv[3] : "1000,10000");
  const fs::path dir = fs::temp_directory_path() / ("kb_teach-" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::create_directories(outDir);
  TeachBench bench(pace, resend, dir);
  bench.measureFixedCosts();
  for (const auto live : sizes) {
    bench.measure(live);
  }
  bench.print();
  bench.report(outDir);
  fs::remove_all(dir);
  return 0;
}
