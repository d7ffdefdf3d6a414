#pragma once

#include <clingo.hh>

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "Operation.hpp"
#include "PatternIndex.hpp"
#include "knowteam/kb/Lesson.hpp"
#include "knowteam/kb/Model.hpp"
#include "knowteam/kb/ProgramDependencies.hpp"

namespace knowteam::kb {

// Sets a clingo configuration entry such as "solve.parallel_mode" (the key is known to exist).
void configureControl(Clingo::Control& control, const std::string& key, const std::string& value);

// The program a knowledge base holds: what was configured, added, grounded, released, taught and
// asked (extension queries), in order. Its meaning is that of grounding all of it in one step:
// clingo's grounding steps are only a way to get there faster. So it says when a new step may be
// grounded on its own with the same result (nothing grounded before may read what the step
// defines) and otherwise replays itself into a fresh Control in one step.
class LiveProgram {
 public:
  using Section = std::pair<std::string, std::size_t>;  // name, number of parameters

  void push(Operation op);
  void popLast();
  // Takes out the Teach operation of this lesson / the Extend operation of this query.
  void removeLesson(Clingo::Symbol guard);
  void removeQuery(QueryId id);
  const std::vector<Operation>& operations() const { return operations_; }
  std::vector<TaughtLesson> lessons() const;
  const Operation* lesson(Clingo::Symbol guard) const;
  void setNote(Clingo::Symbol guard, const std::string& note);

  bool knows(const Section& section) const { return sections_.contains(section); }
  // True if a grounding step has grounded this section.
  bool everGrounded(const Section& section) const;
  // True unless grounding `parts` in a step of its own, on top of what is grounded, is known to
  // give what grounding everything in one step gives.
  bool needsOneStep(const std::vector<ProgramPart>& parts) const;
  // After `parts` were grounded in a step of their own.
  void grounded(const std::vector<ProgramPart>& parts);

  // Replays everything into a fresh Control: configuration, then the texts and one grounding
  // step for every part grounded so far (lessons included), then releases and what is added but
  // not yet grounded; `extend` grounds each extension query in a step of its own afterwards
  // (a query only reads).
  void replayInOneStep(Clingo::Control& control,
                       const std::function<void(Clingo::Control&, const Operation&)>& extend);
  // Indexes what a replay grounded anew, forgetting what taken-out operations read and defined.
  void reindex();

 private:
  struct SectionState {
    // Into analyses_, which hold them as long as their operation is live.
    std::vector<const StatementDependencies*> statements;
    std::set<std::vector<Clingo::Symbol>> groundedWith;  // arguments it was grounded with
    bool textAfterGrounding = false;                     // text added after it was first grounded
  };
  using Analysis = std::shared_ptr<const std::vector<StatementDependencies>>;
  static Analysis analyse(const Operation& op);
  void index(std::size_t i);
  void addGrounded(const StatementDependencies& statement, const std::vector<Clingo::Symbol>& args,
                   bool asReads);
  std::vector<ProgramPart> partsToGround() const;
  // Per operation: an Add whose section is not grounded after it (its text waits for that).
  std::vector<bool> pendingAdds() const;
  std::vector<AtomPattern> defines(const ProgramPart& part, bool& opaque) const;

  std::vector<Operation> operations_;
  std::vector<Analysis> analyses_;  // per operation: its statements (Add, Teach, Extend)
  std::map<Section, SectionState> sections_;
  PatternIndex reads_;    // what grounded statements read
  PatternIndex defines_;  // what grounded statements may define
};

}  // namespace knowteam::kb
