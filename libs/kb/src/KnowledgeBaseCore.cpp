#include "KnowledgeBaseCore.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <malloc.h>

namespace knowteam::kb {

namespace {

using Kind = Operation::Kind;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<char const*> cStrings(const std::vector<std::string>& strings) {
  std::vector<char const*> out;
  out.reserve(strings.size());
  for (const auto& s : strings) {
    out.push_back(s.c_str());
  }
  return out;
}

bool isIdentifier(const std::string& name) {
  // clingo's identifiers: _*[a-z][A-Za-z0-9_']*
  std::size_t i = 0;
  while (i < name.size() && name[i] == '_') {
    ++i;
  }
  if (i == name.size() || !std::islower(static_cast<unsigned char>(name[i]))) {
    return false;
  }
  return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(i), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '\'';
  });
}

// Clingo::Control's constructor leaks its implementation when clingo refuses the options
// (clingo.hh 5.4.1 allocates it before calling clingo_control_new), so bad options are caught
// here with the C API first.
void checkClingoArgs(const std::vector<std::string>& clingoArgs) {
  auto args = cStrings(clingoArgs);
  clingo_control_t* control = nullptr;
  if (!clingo_control_new(args.data(), args.size(), nullptr, nullptr, 20, &control)) {
    const char* message = clingo_error_message();
    throw InputError(std::string("clingo refused its options: ") +
                     (message ? message : "unknown error"));
  }
  clingo_control_free(control);
}

bool isReservedForQueries(const std::string& section) {
  return section.rfind("query", 0) == 0 && section.size() > 5 &&
         std::all_of(section.begin() + 5, section.end(), ::isdigit);
}

void checkSectionName(const std::string& section) {
  if (!isIdentifier(section)) {
    throw InputError("a section name must be an identifier such as 'base' or 'robot', not '" +
                     section + "'");
  }
  if (isReservedForQueries(section)) {
    throw InputError("section names query<N> are reserved for extension queries",
                     Location::ofElement("section " + section));
  }
}

}  // namespace

KnowledgeBaseCore::KnowledgeBaseCore(KnowledgeBaseOptions options)
    : options_(std::move(options)), log_(options_.log) {
  checkClingoArgs(options_.clingoArgs);
  control_ = makeControl();
  if (options_.journal.empty()) {
    return;
  }
  auto contents = Journal::read(options_.journal);
  // Records are folded into the live program without clingo, then grounded in one step: a
  // restart costs in proportion to what is live, not to the history.
  replaying_ = true;
  for (std::size_t i = 0; i < contents.records.size(); ++i) {
    try {
      apply(contents.records[i], nullptr);
    } catch (const Error& e) {
      replaying_ = false;
      throw InputError("journal record cannot be replayed: " + e.message(),
                       Location{options_.journal.string(), contents.lines[i]});
    }
  }
  replaying_ = false;
  try {
    rebuild();
  } catch (const Error& e) {
    throw InputError("the journal's program cannot be grounded: " + e.message(),
                     Location{options_.journal.string()});
  }
  if (contents.damage) {
    journalDamage_ = contents.damage;
    log_.warn("journal damaged: {}", *contents.damage);
  }
  journal_ = std::make_unique<Journal>(options_.journal, contents, options_.syncJournal);
  snapshotBytes_ = journal_->size();
}

KnowledgeBaseCore::~KnowledgeBaseCore() = default;

std::unique_ptr<Clingo::Control> KnowledgeBaseCore::makeControl() {
  auto args = cStrings(options_.clingoArgs);
  std::unique_ptr<Clingo::Control> control;
  try {
    control = std::make_unique<Clingo::Control>(Clingo::StringSpan{args.data(), args.size()},
                                                messages_.logger(), 20);
  } catch (const std::exception& e) {
    throw InputError(std::string("clingo refused its options: ") + e.what());
  }
  groundBudget_.newControl();
  control->register_observer(groundBudget_);
  return control;
}

// ---- program sections ------------------------------------------------------------------------

void KnowledgeBaseCore::check(const std::function<void(Clingo::Control&)>& addTo,
                              const std::string& origin, const std::string& section) {
  // Making a Control costs about half a millisecond, so one scratch Control checks many
  // programs; safety is checked statement by statement, so what it already holds does not matter.
  // It is replaced after a refusal (clingo leaves it unusable) and every kScratchUses checks (it
  // grows like any Control).
  constexpr std::size_t kScratchUses = 256;
  if (!scratch_ || scratchUses_ >= kScratchUses) {
    scratch_ = std::make_unique<Clingo::Control>(Clingo::StringSpan{}, scratchLog_.logger(), 20);
    scratchUses_ = 0;
  }
  ++scratchUses_;
  scratchLog_.clear();
  try {
    addTo(*scratch_);
    scratch_->ground({});
  } catch (const std::exception& e) {
    scratch_.reset();
    throw clingoInputError(renameOrigin(scratchLog_.joined(e.what()), origin), origin, section);
  }
}

void KnowledgeBaseCore::add(const std::string& section, const std::vector<std::string>& params,
                            const std::string& text, const std::string& origin) {
  checkSectionName(section);
  for (const auto& p : params) {
    if (!isIdentifier(p)) {
      throw InputError("section parameter '" + p + "' is not an identifier",
                       Location::ofElement("section " + section));
    }
  }
  // A failed Control::add leaves the Control unusable: parse and check the text on its own first.
  auto paramPtrs = cStrings(params);
  const auto addTo = [&](Clingo::Control& control) {
    control.add(section.c_str(), Clingo::StringSpan{paramPtrs.data(), paramPtrs.size()},
                text.c_str());
  };
  Operation op{
      .kind = Kind::Add, .section = section, .params = params, .text = text, .origin = origin};
  if (replaying_) {
    live_.push(op);
    return;
  }
  check(addTo, origin, section);
  messages_.clear();
  try {
    addTo(*control_);
  } catch (const std::exception& e) {
    const auto message = renameOrigin(messages_.joined(e.what()), origin);
    rebuild();
    throw clingoInputError(message, origin, section);
  }
  for (const auto& m : messages_.messages()) {
    log_.warn("{}", renameOrigin(m, origin));
  }
  live_.push(op);
  record(op);
}

namespace {
std::vector<Clingo::Part> clingoParts(const std::vector<ProgramPart>& parts) {
  std::vector<Clingo::Part> out;
  for (const auto& p : parts) {
    out.emplace_back(p.section.c_str(), Clingo::SymbolSpan{p.args.data(), p.args.size()});
  }
  return out;
}

std::string partsText(const std::vector<ProgramPart>& parts) {
  std::string out;
  for (const auto& p : parts) {
    std::string args;
    for (auto a : p.args) {
      args += (args.empty() ? "" : ",") + a.to_string();
    }
    out += (out.empty() ? "" : " ") + p.section + (args.empty() ? "" : "(" + args + ")");
  }
  return out;
}
}  // namespace

InputError KnowledgeBaseCore::groundError(const std::string& clingoMessage,
                                          const std::vector<ProgramPart>& parts) const {
  return InputError(clingoMessage, Location{{}, 0, 0, "ground " + partsText(parts)});
}

void KnowledgeBaseCore::groundNewest(const std::vector<ProgramPart>& parts,
                                     const std::function<void()>& undo, const Budget& budget) {
  messages_.clear();
  const auto start = Clock::now();
  // Once clasp has found the program unsatisfiable whatever the externals, clingo ignores what
  // later steps would add (no new atoms, no new externals): only a fresh Control grounds them.
  const bool oneStep = lastSolveUnsatisfiable_ || live_.needsOneStep(parts);
  groundBudget_.arm(budget, oneStep ? 4 * lastRebuild_ : std::chrono::milliseconds(0));
  std::string failure;
  bool done = false;
  if (!oneStep) {
    try {
      control_->ground(clingoParts(parts));
      live_.grounded(parts);
      done = true;
    } catch (const std::exception& e) {
      // clingo's state after a failed ground is undefined. An atom defined in an earlier step
      // may not be defined again in a later one, which is no error in one step: try that.
      failure = messages_.joined(e.what());
    }
  }
  if (!done && !groundBudget_.exceeded()) {
    try {
      // What was live before stays indexed as it was: only the new parts are grounded anew.
      rebuild(Reindex::No);
      live_.grounded(parts);
      ++oneStepGroundings_;
      done = true;
    } catch (const Error& e) {
      failure =
          e.message();  // what one step refuses is the error, whatever the step on its own said
    }
  }
  groundBudget_.disarm();
  if (!done) {
    const auto overBudget = groundBudget_.exceeded();
    undo();
    rebuild();  // what was live before grounded in one step before, so it does again
    if (overBudget) {
      ::malloc_trim(0);  // give what the stopped grounding took back to the system
      throw BudgetExceeded(*overBudget);
    }
    throw groundError(failure, parts);
  }
  groundSeconds_ += secondsSince(start);
  externalLiterals_.clear();
  ++groundCalls_;
  for (const auto& m : messages_.messages()) {
    log_.debug("{}", m);
  }
}

void KnowledgeBaseCore::ground(const std::vector<ProgramPart>& parts) {
  for (const auto& p : parts) {
    if (p.section != "base" && !live_.knows({p.section, p.args.size()})) {
      throw StateError("no section '" + p.section + "' with " + std::to_string(p.args.size()) +
                       " parameter(s) has been added");
    }
  }
  Operation op{.kind = Kind::Ground, .parts = parts};
  live_.push(op);
  if (replaying_) {
    return;
  }
  groundNewest(parts, [this] { live_.popLast(); });
  record(op);
}

void KnowledgeBaseCore::checkNewSection(const std::string& section) const {
  checkSectionName(section);
  if (section == "base" || live_.knows({section, 0})) {
    throw InputError("a lesson needs a section of its own; '" + section + "' is taken");
  }
}

// ---- externals -------------------------------------------------------------------------------

bool KnowledgeBaseCore::isGuard(Clingo::Symbol atom) const {
  for (const auto& [id, q] : queries_) {
    if (q.rewritten && q.rewritten->guard == atom) {
      return true;
    }
  }
  return false;
}

Clingo::literal_t KnowledgeBaseCore::externalLiteral(Clingo::Symbol atom, const char* use) {
  if (const auto cached = externalLiterals_.find(atom); cached != externalLiterals_.end()) {
    return cached->second;
  }
  auto atoms = control_->symbolic_atoms();
  auto it = atoms.find(atom);
  if (it == atoms.end() || !it->is_external()) {
    throw StateError("'" + atom.to_string() + "' is not a grounded external");
  }
  if (isGuard(atom)) {
    throw StateError("'" + atom.to_string() + "' guards an extension query; use " + use);
  }
  externalLiterals_.emplace(atom, it->literal());
  return it->literal();
}

void KnowledgeBaseCore::assignExternal(Clingo::Symbol atom, Clingo::TruthValue value) {
  if (replaying_) {
    externals_[atom] = value;  // the rebuild after replaying assigns it
    return;
  }
  control_->assign_external(externalLiteral(atom, "setQueryActive"), value);
  externals_[atom] = value;
  record(Operation{.kind = Kind::Assign, .symbols = {atom}, .truth = value});
}

void KnowledgeBaseCore::assignExternals(
    const std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>>& values) {
  std::vector<Clingo::literal_t> literals;
  literals.reserve(values.size());
  for (const auto& [atom, value] : values) {
    literals.push_back(externalLiteral(atom, "setQueryActive"));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    control_->assign_external(literals[i], values[i].second);
    externals_[values[i].first] = values[i].second;
    if (journal_ && !replaying_) {  // an Operation costs allocations; the cycle is hot
      record(
          Operation{.kind = Kind::Assign, .symbols = {values[i].first}, .truth = values[i].second});
    }
  }
}

void KnowledgeBaseCore::releaseExternal(Clingo::Symbol atom) {
  if (!replaying_) {
    control_->release_external(externalLiteral(atom, "unregister"));
  }
  externals_.erase(atom);
  externalLiterals_.erase(atom);
  Operation op{.kind = Kind::Release, .symbols = {atom}};
  live_.push(op);
  record(op);
}

// ---- configuration ---------------------------------------------------------------------------

void KnowledgeBaseCore::configure(const std::string& key, const std::string& value) {
  auto entry = control_->configuration();
  std::string path;
  std::size_t start = 0;
  while (start <= key.size()) {
    const auto end = std::min(key.find('.', start), key.size());
    const auto part = key.substr(start, end - start);
    auto keys = entry.keys();
    if (std::find_if(keys.begin(), keys.end(), [&](char const* k) { return part == k; }) ==
        keys.end()) {
      throw InputError("clingo has no configuration entry '" + key + "'");
    }
    entry = entry[part.c_str()];
    start = end + 1;
  }
  if (!entry.is_value()) {
    throw InputError("configuration entry '" + key + "' is a group, not a value");
  }
  try {
    entry = value.c_str();
  } catch (const std::exception& e) {
    throw InputError("clingo refused " + key + "=" + value + ": " + e.what());
  }
  solveMode_.clear();  // the user may have changed what solve() keeps in step
  Operation op{.kind = Kind::Configure, .key = key, .value = value};
  live_.push(op);
  record(op);
}

// ---- rebuilding ------------------------------------------------------------------------------

void KnowledgeBaseCore::addRewritten(Clingo::Control& control, const RewrittenQuery& query) {
  control.with_builder([&](Clingo::ProgramBuilder& builder) {
    for (const auto& statement : query.program) {
      builder.add(statement);
    }
  });
}

void KnowledgeBaseCore::groundExtension(Clingo::Control& control, const Operation& op) {
  const auto& q = query(op.id);
  addRewritten(control, *q.rewritten);
  control.ground({{q.rewritten->section.c_str(), {}}});
}

void KnowledgeBaseCore::rebuild(Reindex reindex) {
  const auto start = Clock::now();
  auto fresh = makeControl();
  try {
    live_.replayInOneStep(*fresh, [this](Clingo::Control& control, const Operation& op) {
      groundExtension(control, op);
    });
    for (const auto& [atom, value] : externals_) {
      fresh->assign_external(atom, value);
    }
    for (const auto& [id, q] : queries_) {
      if (q.rewritten) {
        fresh->assign_external(q.rewritten->guard,
                               q.active ? Clingo::TruthValue::True : Clingo::TruthValue::False);
      }
    }
  } catch (const std::exception& e) {
    throw StateError(std::string("grounding the live program failed: ") +
                     messages_.joined(e.what()));
  }
  if (reindex == Reindex::Yes) {
    live_.reindex();
  }
  control_ = std::move(fresh);
  lastSolveUnsatisfiable_ = false;
  lastRebuild_ = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start);
  freeSlots_.insert(releasedSlots_.begin(), releasedSlots_.end());
  releasedSlots_.clear();
  solveMode_.clear();
  externalLiterals_.clear();
}

void KnowledgeBaseCore::compact() {
  const auto released = releasedSections_;
  rebuild();
  releasedSections_ = 0;
  releasedAtoms_ = 0;
  ++compactions_;
  if (journal_) {
    compactJournal();
  }
  log_.debug("compacted: freed {} released sections", released);
}

// ---- snapshot --------------------------------------------------------------------------------

std::shared_ptr<const Snapshot> KnowledgeBaseCore::snapshot() const {
  std::lock_guard lock(snapshotMutex_);
  return snapshot_ ? snapshot_ : std::make_shared<const Snapshot>();
}

// ---- journal ---------------------------------------------------------------------------------

void KnowledgeBaseCore::record(const Operation& op) {
  if (journal_ && !replaying_) {
    journal_->append(op);
    // A snapshot of what is live replaces the history once the history is much larger than
    // the last snapshot: restarts then cost in proportion to the live program, and the
    // rewrites, each in proportion to it too, come ever more rarely.
    if (options_.journalCompactionBytes != 0 &&
        journal_->size() > std::max(options_.journalCompactionBytes, 2 * snapshotBytes_)) {
      compactJournal();
    }
  }
}

void KnowledgeBaseCore::compactJournal() {
  journal_->rewrite(liveRecords());
  snapshotBytes_ = journal_->size();
  ++journalSnapshots_;
}

std::vector<Operation> KnowledgeBaseCore::liveRecords() const {
  std::vector<Operation> out;
  for (auto op : live_.operations()) {
    if (op.kind == Kind::Extend) {
      const auto& q = query(op.id);
      if (!q.journaled) {
        continue;  // lives in this process only
      }
      op.active = q.active;
      op.lifetime = q.remaining;
    }
    out.push_back(std::move(op));
  }
  std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>> externals(externals_.begin(),
                                                                       externals_.end());
  std::sort(externals.begin(), externals.end());  // a journal that does not depend on hashing
  for (const auto& [atom, value] : externals) {
    out.push_back(Operation{.kind = Kind::Assign, .symbols = {atom}, .truth = value});
  }
  for (const auto& [id, q] : queries_) {
    if (!q.extension && q.journaled) {
      out.push_back(Operation{.kind = Kind::RegisterFilter,
                              .symbols = q.templates.templates(),
                              .id = id,
                              .lifetime = q.remaining});
    }
  }
  return out;
}

void KnowledgeBaseCore::saveJournal(const std::filesystem::path& path) const {
  Journal::write(path, liveRecords(), options_.syncJournal);
}

void KnowledgeBaseCore::loadJournal(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) {
    throw InputError("no such journal file", Location{path.string()});
  }
  const auto contents = Journal::read(path);
  std::map<QueryId, QueryId> remap;
  for (std::size_t i = 0; i < contents.records.size(); ++i) {
    try {
      apply(contents.records[i], &remap);
    } catch (const Error& e) {
      throw InputError("journal record cannot be applied: " + e.message(),
                       Location{path.string(), contents.lines[i]});
    }
  }
  if (contents.damage) {
    log_.warn("{}: read only up to the damage ({})", path.string(), *contents.damage);
  }
}

void KnowledgeBaseCore::apply(const Operation& op, std::map<QueryId, QueryId>* remap) {
  const auto mapped = [&](QueryId id) {
    if (!remap) {
      return id;
    }
    const auto it = remap->find(id);
    if (it == remap->end()) {
      throw InputError("journal refers to query " + std::to_string(id) + " before registering it");
    }
    return it->second;
  };
  const auto lifetime = op.lifetime ? Lifetime::forSolves(*op.lifetime) : Lifetime{};
  switch (op.kind) {
    case Kind::Configure:
      configure(op.key, op.value);
      break;
    case Kind::Add:
      add(op.section, op.params, op.text, op.origin);
      break;
    case Kind::Ground:
      ground(op.parts);
      break;
    case Kind::Assign:
      assignExternal(op.symbols.at(0), op.truth);
      break;
    case Kind::Release:
      releaseExternal(op.symbols.at(0));
      break;
    case Kind::Extend: {
      const QueryId id = remap ? nextId_ : std::max(op.id, nextId_);
      doExtend(id, op.text, FilterQuery(op.symbols), lifetime, op.active, {}, op.origin);
      if (remap) {
        (*remap)[op.id] = id;
      }
      break;
    }
    case Kind::SetActive:
      setQueryActive(mapped(op.id), op.active);
      break;
    case Kind::RegisterFilter: {
      if (!remap) {
        nextId_ = std::max(op.id, nextId_);
      }
      const auto id = registerFilter(FilterQuery(op.symbols), lifetime, {});
      if (remap) {
        (*remap)[op.id] = id;
      }
      break;
    }
    case Kind::Unregister:
      unregister(mapped(op.id));
      break;
    case Kind::Lifetime: {
      auto& q = query(mapped(op.id));
      q.remaining = op.lifetime;
      record(op);
      break;
    }
    case Kind::Teach:
      applyLesson(op);
      break;
    case Kind::Forget:
      forget(op.symbols.at(0), op.note);
      break;
  }
}

}  // namespace knowteam::kb
