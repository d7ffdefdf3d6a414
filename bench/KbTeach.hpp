#pragma once

// The workloads of bench/kb_teach (issue 19): a base program with rules over the taught
// predicates, the Informs that fill a knowledge base to L live Informs, and the Informs measured
// on top of them, in two kinds: (a) facts of predicates no rule reads (a grounding step of their
// own) and (b) facts of predicates the base rules read (the live program grounded anew in one
// step). Also the journal a `knowteam agent` has after L accepted Informs, written directly.
#include <clingo.hh>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "knowteam/core/RecordFile.hpp"
#include "knowteam/dialogue/DialogueManager.hpp"
#include "knowteam/dialogue/GuardedProgram.hpp"
#include "knowteam/dialogue/Identity.hpp"

namespace knowteam::bench::teach {

enum class Workload { Unread, Read };

inline const char* tag(Workload w) {
  return w == Workload::Unread ? "a" : "b";
}

inline const char* describe(Workload w) {
  return w == Workload::Unread ? "(a) facts no rule reads" : "(b) facts the base rules read";
}

constexpr std::size_t kRooms = 50;

inline std::string room(std::size_t k) {
  return "room" + std::to_string(k % kRooms + 1);
}

// What the agent is started with (`knowteam agent`'s "programs", added to base and grounded).
inline std::string baseProgram() {
  std::string out;
  for (std::size_t r = 0; r < kRooms; ++r) {
    out += "room(" + room(r) + "). ";
  }
  return out +
         "\ngraspable(X) :- cup(X).\n"
         "located(X) :- at(X,_).\n"
         "occupied(R) :- at(_,R).\n"
         ":- at(X,R), not room(R).\n"
         ":- at(X,R1), at(X,R2), R1 != R2.\n";
}

// The k-th Inform of the fill: a cup and where it is.
inline std::string fillRules(std::size_t k) {
  const std::string cup = "c" + std::to_string(k);
  return "cup(" + cup + "). at(" + cup + ", " + room(k) + ").";
}

// The k-th measured Inform.
inline std::string measuredRules(Workload w, std::size_t k) {
  const std::string thing = "d" + std::to_string(k);
  if (w == Workload::Unread) {
    return "colour(" + thing + ", red). weight(" + thing + ", " + std::to_string(k % 9 + 1) + ").";
  }
  return "cup(" + thing + "). at(" + thing + ", " + room(k + 7) + ").";
}

// An Inform as DialogueManager teaches it (libs/dialogue/src/DialogueManager.cpp): its guard
// informed(<sequence>, "<sender>-<act id>"), section, origin and guarded text.
struct TaughtInform {
  std::string rules;  // as the teacher wrote them
  Clingo::Symbol guard;
  std::string section;
  std::string origin;
  std::string text;
  std::string note;  // what the journal keeps with it: who, when, the reply
};

inline TaughtInform asTaught(const std::string& rules, std::uint64_t sequence,
                             const dialogue::Identity& from, std::uint64_t actId) {
  TaughtInform t;
  t.rules = rules;
  t.guard = dialogue::informGuard(sequence, from.id, actId);
  t.section = "inform_" + from.id.toString() + "_" + std::to_string(actId);
  t.origin = "inform " + std::to_string(actId) + " from " + from.name;
  t.text = dialogue::guardProgram(rules, t.guard, t.origin).text;
  t.note = nlohmann::json{{"sender", from.id.toString()},
                          {"act", actId},
                          {"timeNs", dialogue::wallClockNs()},
                          {"accepted", true},
                          {"reason", "taught"}}
               .dump();
  return t;
}

constexpr std::uint64_t kFillActIds = 1'000'000;

// The fill: L Informs from the teachers in turn, sequence numbers 1..L.
inline std::vector<TaughtInform> fillInforms(std::size_t count,
                                             const std::vector<dialogue::Identity>& teachers) {
  std::vector<TaughtInform> out;
  out.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    out.push_back(asTaught(fillRules(k), k + 1, teachers[k % teachers.size()], kFillActIds + k));
  }
  return out;
}

// The journal (docs/formats/journal.md, version 2) of an agent that was started with the base
// program and then taught `fill` through DialogueManager: one `add` and one `ground` record for
// the base, one `teach` record per Inform, as KnowledgeBase::teach writes them.
inline void writeJournal(const std::filesystem::path& path, const std::vector<TaughtInform>& fill) {
  using nlohmann::json;
  std::vector<std::string> payloads;
  payloads.push_back(json{
      {"op", "add"},
      {"section", "base"},
      {"params", json::array()},
      {"text", baseProgram()},
      {"origin",
       "base.lp"}}.dump());
  payloads.push_back(json{{"op", "ground"},
                          {"parts", json::array({{{"section", "base"}, {"args", json::array()}}})}}
                         .dump());
  for (const auto& t : fill) {
    payloads.push_back(json{
        {"op", "teach"},
        {"section", t.section},
        {"text", t.text},
        {"origin", t.origin},
        {"guard", t.guard.to_string()},
        {"released", json::array()},
        {"note", t.note}}.dump());
  }
  std::filesystem::remove(path);
  RecordFile file(path, "knowteam-kb-journal 2", RecordFileContents{}, true);
  file.rewrite(payloads, 1);
}

// Latencies of one measured run, and how long the whole run took.
struct Run {
  std::vector<double> ms;
  double seconds = 0;
  std::uint64_t groundCalls = 0, oneStepGroundings = 0;  // of the knowledge base, during the run
  double groundMs = 0, solveMs = 0;                      // per Inform, from its statistics
  std::uint64_t resends = 0;                             // answered from the act log
  std::size_t missed = 0;  // taught cups without graspable/1 in the model after the run

  double percentile(double q) const {
    if (ms.empty()) {
      return 0;
    }
    auto sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
    return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
  }
  double perSecond() const { return seconds > 0 ? static_cast<double>(ms.size()) / seconds : 0; }
};

inline void addStatistics(Run& run, const kb::Statistics& before, const kb::Statistics& after) {
  const auto n = static_cast<double>(std::max<std::size_t>(1, run.ms.size()));
  run.groundCalls = after.groundCalls - before.groundCalls;
  run.oneStepGroundings = after.oneStepGroundings - before.oneStepGroundings;
  run.groundMs = (after.groundSeconds - before.groundSeconds) * 1e3 / n;
  run.solveMs = (after.solveSeconds - before.solveSeconds) * 1e3 / n;
}

// Wrong answers: measured cups (d<k>) in `model` for which graspable(d<k>) is missing. Grounded
// in a step of its own, `cup(d1).` is not seen by the base rule `graspable(X) :- cup(X).`.
inline std::size_t missedGraspable(const std::vector<Clingo::Symbol>& model) {
  std::ptrdiff_t cups = 0;
  for (auto s : model) {
    if (s.type() != Clingo::SymbolType::Function || s.arguments().size() != 1 ||
        s.arguments()[0].type() != Clingo::SymbolType::Function ||
        s.arguments()[0].name()[0] != 'd') {
      continue;
    }
    const std::string_view name = s.name();
    cups += name == "cup" ? 1 : name == "graspable" ? -1 : 0;
  }
  return static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, cups));
}

// How many Informs a run measures: `most`, or fewer once `seconds` have passed, but at least
// `least` (a run of re-grounding Informs at 10,000 live ones takes over a second an Inform).
struct Pace {
  std::size_t most = 300;
  std::size_t least = 15;
  double seconds = 8;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

  bool more(std::size_t done) const {
    const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - start;
    return done < most && (done < least || spent.count() < seconds);
  }
  Pace restarted() const {
    Pace p = *this;
    p.start = std::chrono::steady_clock::now();
    return p;
  }
};

// Hands out the numbers of the Informs of a run to the teachers' threads, in order, until the
// run's pace says it is done.
class InformCounter {
 public:
  explicit InformCounter(const Pace& pace) : pace_(pace) {}
  // The next Inform's number, or nullopt when the run is done.
  std::optional<std::size_t> next() {
    const std::size_t k = next_.fetch_add(1);
    return pace_.more(k) ? std::optional<std::size_t>(k) : std::nullopt;
  }

 private:
  Pace pace_;
  std::atomic<std::size_t> next_{0};
};

inline double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// End to end (bench/kb_teach_agent.cpp): an agent as `knowteam agent` composes it, opened on
// `journal` (its act log next to it), and `teachers` DialogueAgent clients in the same process,
// each on its own thread sending its share of `informs` measured Informs of workload `w` with
// requestReliably, one after another, until the run's pace says it is done.
Run teachOverNetwork(const std::filesystem::path& journal, const dialogue::Identity& agent,
                     const std::vector<dialogue::Identity>& teachers, std::size_t teacherCount,
                     Workload w, const Pace& pace, std::chrono::milliseconds resend);

}  // namespace knowteam::bench::teach
