#include "LiveProgram.hpp"

#include <algorithm>

namespace knowteam::kb {

namespace {

using Kind = Operation::Kind;

std::vector<char const*> cStrings(const std::vector<std::string>& strings) {
  std::vector<char const*> out;
  for (const auto& s : strings) {
    out.push_back(s.c_str());
  }
  return out;
}

std::vector<Clingo::Part> clingoParts(const std::vector<ProgramPart>& parts) {
  std::vector<Clingo::Part> out;
  for (const auto& p : parts) {
    out.emplace_back(p.section.c_str(), Clingo::SymbolSpan{p.args.data(), p.args.size()});
  }
  return out;
}

bool samePart(const ProgramPart& a, const ProgramPart& b) {
  return a.section == b.section && a.args == b.args;
}

bool grounds(const Operation& op, const std::string& section, std::size_t arity) {
  return op.kind == Kind::Ground &&
         std::any_of(op.parts.begin(), op.parts.end(), [&](const ProgramPart& p) {
           return p.section == section && p.args.size() == arity;
         });
}

}  // namespace

void configureControl(Clingo::Control& control, const std::string& key, const std::string& value) {
  auto entry = control.configuration();
  std::size_t start = 0;
  while (start <= key.size()) {
    const auto end = std::min(key.find('.', start), key.size());
    entry = entry[key.substr(start, end - start).c_str()];
    start = end + 1;
  }
  entry = value.c_str();
}

LiveProgram::Analysis LiveProgram::analyse(const Operation& op) {
  switch (op.kind) {
    case Kind::Add:
      return std::make_shared<const std::vector<StatementDependencies>>(
          programDependencies(op.text, op.section, op.params));
    case Kind::Teach:
      return std::make_shared<const std::vector<StatementDependencies>>(
          programDependencies(op.text, op.section, {}));
    case Kind::Extend: {
      // A query defines only query<N>(...) atoms; its capturing rules read what its heads name
      // (indexed as reads, see index()).
      return std::make_shared<const std::vector<StatementDependencies>>(
          programDependencies(op.text, "query", {}));
    }
    default:
      return nullptr;
  }
}

void LiveProgram::push(Operation op) {
  operations_.push_back(std::move(op));
  analyses_.push_back(analyse(operations_.back()));
  index(operations_.size() - 1);
}

void LiveProgram::index(std::size_t i) {
  const auto& op = operations_[i];
  const auto& analysis = analyses_[i];
  if (op.kind == Kind::Add || op.kind == Kind::Teach) {
    sections_.try_emplace(Section{op.section, op.params.size()});
    for (const auto& s : *analysis) {
      auto& state = sections_[Section{s.section, s.params.size()}];
      state.statements.push_back(&s);
      state.textAfterGrounding = !state.groundedWith.empty();
    }
  } else if (op.kind == Kind::Extend) {
    for (const auto& s : *analysis) {
      addGrounded(s, {}, true);
    }
  }
}

void LiveProgram::popLast() {
  operations_.pop_back();
  analyses_.pop_back();
  reindex();
}

void LiveProgram::removeLesson(Clingo::Symbol guard) {
  for (std::size_t i = 0; i < operations_.size(); ++i) {
    const auto& op = operations_[i];
    if (op.kind != Kind::Teach || op.symbols.at(0) != guard) {
      continue;
    }
    const bool ownSectionOnly =
        std::all_of(analyses_[i]->begin(), analyses_[i]->end(),
                    [&](const StatementDependencies& s) { return s.section == op.section; });
    sections_.erase(Section{op.section, 0});
    operations_.erase(operations_.begin() + static_cast<std::ptrdiff_t>(i));
    analyses_.erase(analyses_.begin() + static_cast<std::ptrdiff_t>(i));
    if (!ownSectionOnly) {
      reindex();  // its text opened other sections, which point into its statements
    }
    return;
  }
}

void LiveProgram::removeQuery(QueryId id) {
  for (std::size_t i = 0; i < operations_.size(); ++i) {
    if (operations_[i].kind == Kind::Extend && operations_[i].id == id) {
      // What it read stays indexed until the next replay: a released query's rules cannot fire,
      // so this only errs towards grounding in one step.
      operations_.erase(operations_.begin() + static_cast<std::ptrdiff_t>(i));
      analyses_.erase(analyses_.begin() + static_cast<std::ptrdiff_t>(i));
      return;
    }
  }
}

bool LiveProgram::everGrounded(const Section& section) const {
  return std::any_of(operations_.begin(), operations_.end(), [&](const Operation& op) {
    return grounds(op, section.first, section.second);
  });
}

std::vector<TaughtLesson> LiveProgram::lessons() const {
  std::vector<TaughtLesson> out;
  for (const auto& op : operations_) {
    if (op.kind == Kind::Teach) {
      out.push_back(TaughtLesson{op.symbols.at(0), op.section, op.note});
    }
  }
  return out;
}

const Operation* LiveProgram::lesson(Clingo::Symbol guard) const {
  for (const auto& op : operations_) {
    if (op.kind == Kind::Teach && op.symbols.at(0) == guard) {
      return &op;
    }
  }
  return nullptr;
}

void LiveProgram::setNote(Clingo::Symbol guard, const std::string& note) {
  for (auto& op : operations_) {
    if (op.kind == Kind::Teach && op.symbols.at(0) == guard) {
      op.note = note;
    }
  }
}

std::vector<AtomPattern> LiveProgram::defines(const ProgramPart& part, bool& opaque) const {
  std::vector<AtomPattern> out;
  const auto it = sections_.find(Section{part.section, part.args.size()});
  if (it == sections_.end()) {
    return out;
  }
  for (const auto* s : it->second.statements) {
    opaque = opaque || s->opaque;
    for (const auto& d : s->defines) {
      out.push_back(d.instantiated(s->params, part.args));
    }
  }
  return out;
}

bool LiveProgram::needsOneStep(const std::vector<ProgramPart>& parts) const {
  if (reads_.opaque()) {
    return true;
  }
  for (const auto& part : parts) {
    const auto it = sections_.find(Section{part.section, part.args.size()});
    if (it == sections_.end()) {
      continue;
    }
    // Text added to a section after it was grounded belongs to its earlier groundings too; a
    // part grounded again would define its atoms twice.
    if (it->second.textAfterGrounding || it->second.groundedWith.contains(part.args)) {
      return true;
    }
    bool opaque = false;
    const auto defined = defines(part, opaque);
    if (opaque || std::any_of(defined.begin(), defined.end(), [&](const AtomPattern& d) {
          return reads_.mayMatch(d) || defines_.mayMatch(d);
        })) {
      return true;
    }
  }
  return false;
}

void LiveProgram::addGrounded(const StatementDependencies& s,
                              const std::vector<Clingo::Symbol>& args, bool asReads) {
  if (s.opaque) {
    reads_.addOpaque();
  }
  for (const auto& r : s.reads) {
    reads_.add(r.instantiated(s.params, args));
  }
  for (const auto& d : s.defines) {
    (asReads ? reads_ : defines_).add(d.instantiated(s.params, args));
  }
}

void LiveProgram::grounded(const std::vector<ProgramPart>& parts) {
  for (const auto& part : parts) {
    const auto it = sections_.find(Section{part.section, part.args.size()});
    if (it == sections_.end()) {
      continue;
    }
    it->second.groundedWith.insert(part.args);
    it->second.textAfterGrounding = false;
    for (const auto* s : it->second.statements) {
      addGrounded(*s, part.args, false);
    }
  }
}

std::vector<ProgramPart> LiveProgram::partsToGround() const {
  std::vector<ProgramPart> out;
  const auto add = [&](const ProgramPart& p) {
    if (std::none_of(out.begin(), out.end(),
                     [&](const ProgramPart& q) { return samePart(p, q); })) {
      out.push_back(p);
    }
  };
  for (const auto& op : operations_) {
    if (op.kind == Kind::Ground) {
      for (const auto& p : op.parts) {
        add(p);
      }
    } else if (op.kind == Kind::Teach) {
      out.push_back(ProgramPart{op.section, {}});  // its own section: never grounded twice
    }
  }
  return out;
}

void LiveProgram::reindex() {
  sections_.clear();
  reads_.clear();
  defines_.clear();
  for (std::size_t i = 0; i < operations_.size(); ++i) {
    index(i);
  }
  for (auto& [section, state] : sections_) {
    state.textAfterGrounding = false;
  }
  grounded(partsToGround());
  const auto pending = pendingAdds();
  for (std::size_t i = 0; i < operations_.size(); ++i) {
    if (!pending[i]) {
      continue;
    }
    auto& state = sections_[Section{operations_[i].section, operations_[i].params.size()}];
    state.textAfterGrounding = !state.groundedWith.empty();  // its text is not grounded yet
  }
}

std::vector<bool> LiveProgram::pendingAdds() const {
  std::vector<bool> pending(operations_.size(), false);
  std::set<Section> groundedLater;
  for (std::size_t i = operations_.size(); i-- > 0;) {
    const auto& op = operations_[i];
    if (op.kind == Kind::Ground) {
      for (const auto& p : op.parts) {
        groundedLater.emplace(p.section, p.args.size());
      }
    } else if (op.kind == Kind::Add) {
      pending[i] = !groundedLater.contains(Section{op.section, op.params.size()});
    }
  }
  return pending;
}

void LiveProgram::replayInOneStep(
    Clingo::Control& control,
    const std::function<void(Clingo::Control&, const Operation&)>& extend) {
  const auto pending = pendingAdds();
  const auto addText = [&](const Operation& op) {
    auto params = cStrings(op.params);
    control.add(op.section.c_str(), Clingo::StringSpan{params.data(), params.size()},
                op.text.c_str());
  };
  // Lessons are many small texts: clingo parses them as one, each under its own #program.
  std::string lessons;
  for (std::size_t i = 0; i < operations_.size(); ++i) {
    const auto& op = operations_[i];
    if (op.kind == Kind::Configure) {
      configureControl(control, op.key, op.value);
    } else if (op.kind == Kind::Add && !pending[i]) {
      addText(op);
    } else if (op.kind == Kind::Teach) {
      lessons += "#program " + op.section + ".\n" + op.text + "\n";
    }
  }
  if (!lessons.empty()) {
    control.add("base", {}, lessons.c_str());
  }
  const auto parts = partsToGround();
  if (!parts.empty()) {
    control.ground(clingoParts(parts));
  }
  for (std::size_t i = 0; i < operations_.size(); ++i) {
    const auto& op = operations_[i];
    if (op.kind == Kind::Release) {
      control.release_external(op.symbols.at(0));
    } else if (op.kind == Kind::Add && pending[i]) {
      addText(op);
    }
  }
  for (const auto& op : operations_) {
    if (op.kind == Kind::Extend) {
      extend(control, op);
    }
  }
}

}  // namespace knowteam::kb
