// The taught half of KnowledgeBaseCore: lessons (docs/formats/speech-acts.md), each one record.
#include "KnowledgeBaseCore.hpp"

namespace knowteam::kb {

namespace {

using Kind = Operation::Kind;

}  // namespace

std::optional<bool> KnowledgeBaseCore::consistent(
    std::optional<std::chrono::milliseconds> timeLimit) {
  SolveOptions options{1, false, {}, timeLimit};
  const auto result = solve(options);
  if (result.interrupted) {
    return std::nullopt;
  }
  return result.satisfiable;
}

namespace {
// A lesson's guard as clingo holds it. Once the live program is unsatisfiable whatever the
// externals, clingo stops taking in what follows the conflict, externals included: then there is
// no guard to set, and none is needed (there is no model either way; a rebuild sets them all).
std::optional<Clingo::literal_t> guardLiteral(Clingo::Control& control, Clingo::Symbol guard) {
  auto atoms = control.symbolic_atoms();
  auto it = atoms.find(guard);
  if (it == atoms.end() || !it->is_external()) {
    return std::nullopt;
  }
  return it->literal();
}
}  // namespace

void KnowledgeBaseCore::setGuard(Clingo::Symbol guard, Clingo::TruthValue value) {
  externals_[guard] = value;
  if (replaying_) {
    return;
  }
  if (const auto literal = guardLiteral(*control_, guard)) {
    control_->assign_external(*literal, value);
  }
}

void KnowledgeBaseCore::dropLesson(Clingo::Symbol guard) {
  if (!replaying_) {
    if (const auto literal = guardLiteral(*control_, guard)) {
      control_->release_external(*literal);
    }
    ++releasedSections_;  // its rules stay in clingo until the next rebuild
  }
  externals_.erase(guard);
  externalLiterals_.erase(guard);
  live_.removeLesson(guard);
}

LessonOutcome KnowledgeBaseCore::teach(const Lesson& lesson) {
  checkNewSection(lesson.section);
  const auto addTo = [&](Clingo::Control& control) {
    control.add(lesson.section.c_str(), {}, lesson.text.c_str());
  };
  check(addTo, lesson.origin, lesson.section);
  messages_.clear();
  try {
    addTo(*control_);
  } catch (const std::exception& e) {
    const auto message = renameOrigin(messages_.joined(e.what()), lesson.origin);
    rebuild();
    throw clingoInputError(message, lesson.origin, lesson.section);
  }
  Operation op{.kind = Kind::Teach,
               .section = lesson.section,
               .text = lesson.text,
               .origin = lesson.origin,
               .symbols = {lesson.guard}};
  live_.push(op);
  groundNewest(
      {ProgramPart{lesson.section, {}}}, [&] { live_.removeLesson(lesson.guard); }, lesson.budget);
  setGuard(lesson.guard, Clingo::TruthValue::True);

  LessonOutcome outcome;
  const auto sat = consistent(lesson.budget.solveTime);
  outcome.accepted = sat.value_or(false);
  if (!sat) {
    outcome.reason = "checking that it keeps the knowledge base consistent takes longer than " +
                     std::to_string(lesson.budget.solveTime->count()) +
                     " ms (the budget of a request)";
  } else if (!outcome.accepted && lesson.exception) {
    outcome = overrideConflicts(lesson);
  } else if (!outcome.accepted) {
    outcome.reason =
        "it would make the knowledge base inconsistent (no answer set); send it as an exception "
        "to let it override earlier taught knowledge";
  }
  if (!outcome.accepted) {
    dropLesson(lesson.guard);
    consistent();  // the latest models are those without it again
    return outcome;
  }
  op.released = outcome.overridden;
  op.note = lesson.note ? lesson.note(outcome) : std::string();
  live_.setNote(lesson.guard, op.note);
  record(op);  // one record: the lesson and what it switched off, or nothing at all
  return outcome;
}

LessonOutcome KnowledgeBaseCore::overrideConflicts(const Lesson& lesson) {
  // Switch earlier lessons off, newest first, until the knowledge base is consistent; then switch
  // back on every one that is not needed off.
  std::vector<Clingo::Symbol> candidates;
  for (const auto& taught : live_.lessons()) {
    if (taught.guard != lesson.guard && (!lesson.mayOverride || lesson.mayOverride(taught.guard))) {
      candidates.push_back(taught.guard);
    }
  }
  std::vector<Clingo::Symbol> off;
  bool restored = false;
  for (auto it = candidates.rbegin(); it != candidates.rend() && !restored; ++it) {
    setGuard(*it, Clingo::TruthValue::False);
    off.push_back(*it);
    restored = consistent(lesson.budget.solveTime).value_or(false);
  }
  LessonOutcome outcome;
  if (!restored) {
    for (auto g : off) {
      setGuard(g, Clingo::TruthValue::True);
    }
    outcome.reason = candidates.empty()
                         ? "it contradicts knowledge that this exception may not switch off"
                         : "it contradicts knowledge that was not taught or that this exception "
                           "may not switch off, so no exception helps";
    return outcome;
  }
  for (auto g : off) {
    setGuard(g, Clingo::TruthValue::True);
    if (!consistent(lesson.budget.solveTime).value_or(false)) {
      setGuard(g, Clingo::TruthValue::False);
      outcome.overridden.push_back(g);
    }
  }
  for (auto g : outcome.overridden) {
    dropLesson(g);
  }
  outcome.accepted = true;
  return outcome;
}

void KnowledgeBaseCore::forget(Clingo::Symbol guard, const std::string& note) {
  if (!live_.lesson(guard)) {
    throw StateError("no lesson guarded by '" + guard.to_string() + "' is in force");
  }
  dropLesson(guard);
  record(Operation{.kind = Kind::Forget, .symbols = {guard}, .note = note});
}

void KnowledgeBaseCore::applyLesson(const Operation& op) {
  for (auto g : op.released) {
    if (live_.lesson(g)) {
      dropLesson(g);
    }
  }
  live_.push(op);
  if (!replaying_) {
    control_->add(op.section.c_str(), {}, op.text.c_str());
    groundNewest({ProgramPart{op.section, {}}}, [&] { live_.removeLesson(op.symbols.at(0)); });
  }
  setGuard(op.symbols.at(0), Clingo::TruthValue::True);
  record(op);
}

}  // namespace knowteam::kb
