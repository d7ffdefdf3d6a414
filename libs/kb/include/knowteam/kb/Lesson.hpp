#pragma once

#include <clingo.hh>

#include <functional>
#include <string>
#include <vector>

#include "knowteam/kb/Budget.hpp"

namespace knowteam::kb {

struct LessonOutcome;

// Knowledge somebody taught, made revocable: every rule of `text` has the external `guard` in its
// body, and the text declares it (dialogue::guardProgram writes such texts). A lesson is part of
// the live program like a base program: the knowledge base's models are those of grounding all of
// it in one step, whatever the order it was taught in (docs/formats/speech-acts.md).
struct Lesson {
  std::string section;  // a new section of its own, e.g. inform_<sender>_<act id>
  Clingo::Symbol guard;
  std::string text;
  std::string origin;  // names the text in errors
  // An exception may switch off earlier lessons it contradicts: those for which `mayOverride`
  // holds, newest first, until the knowledge base is consistent again.
  bool exception = false;
  std::function<bool(Clingo::Symbol guard)> mayOverride;
  // Kept with the lesson in the journal (e.g. who taught it and the reply they got); made from
  // the outcome just before the lesson is written, so it survives exactly when the lesson does.
  std::function<std::string(const LessonOutcome&)> note;
  // What grounding it and checking that the knowledge base stays consistent may cost.
  Budget budget;
};

struct LessonOutcome {
  bool accepted = false;
  std::string reason;                      // why it was refused
  std::vector<Clingo::Symbol> overridden;  // earlier lessons an exception switched off for good
};

// A lesson in force.
struct TaughtLesson {
  Clingo::Symbol guard;
  std::string section;
  std::string note;
};

}  // namespace knowteam::kb
