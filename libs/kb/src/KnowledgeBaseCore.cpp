#include "KnowledgeBaseCore.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>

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

// Where in `text` a rule defines an atom of signature `wanted`, to say where a redefinition is.
std::optional<Clingo::Location> definitionOf(const std::string& text, const Signature& wanted) {
  std::optional<Clingo::Location> found;
  try {
    Clingo::parse_program(text.c_str(), [&](const Clingo::AST::Statement& statement) {
      if (found || !statement.data.is<Clingo::AST::Rule>()) {
        return;
      }
      for (const auto& head : headSignatures(statement.data.get<Clingo::AST::Rule>())) {
        if (std::string_view(head.name) == wanted.name && head.arity == wanted.arity &&
            head.positive == wanted.positive) {
          found = statement.location;
        }
      }
    });
  } catch (const std::exception&) {
    return std::nullopt;
  }
  return found;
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

}  // namespace

KnowledgeBaseCore::KnowledgeBaseCore(KnowledgeBaseOptions options)
    : options_(std::move(options)), log_(options_.log) {
  checkClingoArgs(options_.clingoArgs);
  control_ = makeControl();
  if (options_.journal.empty()) {
    return;
  }
  auto contents = Journal::read(options_.journal);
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
  if (contents.tornTail) {
    tornTail_ = contents.tornTail;
    log_.warn("{}: dropped a torn last record ({}); everything before it was replayed",
              options_.journal.string(), *contents.tornTail);
  }
  journal_ = std::make_unique<Journal>(options_.journal, contents.goodBytes, options_.syncJournal);
}

KnowledgeBaseCore::~KnowledgeBaseCore() = default;

std::unique_ptr<Clingo::Control> KnowledgeBaseCore::makeControl() {
  auto args = cStrings(options_.clingoArgs);
  try {
    return std::make_unique<Clingo::Control>(Clingo::StringSpan{args.data(), args.size()},
                                             messages_.logger(), 20);
  } catch (const std::exception& e) {
    throw InputError(std::string("clingo refused its options: ") + e.what());
  }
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
  if (!isIdentifier(section)) {
    throw InputError("a section name must be an identifier such as 'base' or 'robot', not '" +
                     section + "'");
  }
  for (const auto& p : params) {
    if (!isIdentifier(p)) {
      throw InputError("section parameter '" + p + "' is not an identifier",
                       Location::ofElement("section " + section));
    }
  }
  if (section.rfind("query", 0) == 0 && section.size() > 5 &&
      std::all_of(section.begin() + 5, section.end(), ::isdigit)) {
    throw InputError("section names query<N> are reserved for extension queries",
                     Location::ofElement("section " + section));
  }
  // A failed Control::add leaves the Control unusable: parse and check the text on its own first.
  auto paramPtrs = cStrings(params);
  const auto addTo = [&](Clingo::Control& control) {
    control.add(section.c_str(), Clingo::StringSpan{paramPtrs.data(), paramPtrs.size()},
                text.c_str());
  };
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
  Operation op{
      .kind = Kind::Add, .section = section, .params = params, .text = text, .origin = origin};
  sections_.emplace(section, params.size());
  // `#program name(params).` inside the text opens further sections.
  Clingo::parse_program(text.c_str(), [this](const Clingo::AST::Statement& statement) {
    if (statement.data.is<Clingo::AST::Program>()) {
      const auto& program = statement.data.get<Clingo::AST::Program>();
      sections_.emplace(program.name, program.parameters.size());
    }
  });
  program_.push_back(op);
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

void KnowledgeBaseCore::failGround(const std::exception& e, const std::vector<ProgramPart>& parts) {
  std::string message = messages_.joined(e.what());
  Location where{{}, 0, 0, "ground " + partsText(parts)};
  // clingo says "redefinition of atom <'a(1)',7>" without a position: find the rule that
  // defines it in the sections being grounded, newest text first.
  constexpr std::string_view kRedefinition = "redefinition of atom <'";
  const auto found = message.find(kRedefinition);
  const auto close =
      found == std::string::npos ? found : message.rfind("',", message.find('>', found));
  if (found != std::string::npos && close != std::string::npos && close > found) {
    const auto begin = found + kRedefinition.size();
    const std::string atom = message.substr(begin, close - begin);
    message = "error: " + message +
              " (it is defined in an earlier grounding step, and clingo's module property "
              "forbids defining it again)";
    try {
      const auto wanted = Signature::of(Clingo::parse_term(atom.c_str()));
      const auto grounded = [&](const std::string& section) {
        return std::any_of(parts.begin(), parts.end(),
                           [&](const ProgramPart& p) { return p.section == section; });
      };
      for (auto it = program_.rbegin(); it != program_.rend(); ++it) {
        if (it->kind != Kind::Add || !grounded(it->section)) {
          continue;
        }
        if (const auto at = definitionOf(it->text, wanted)) {
          where =
              Location{it->origin, at->begin_line(), at->begin_column(), "section " + it->section};
          break;
        }
      }
    } catch (const std::exception&) {
      // The message stays as clingo wrote it.
    }
  }
  rebuild();  // clingo's state after a failed ground is undefined: go back to the last good one
  throw InputError(message, where);
}

void KnowledgeBaseCore::ground(const std::vector<ProgramPart>& parts) {
  for (const auto& p : parts) {
    if (p.section != "base" && !sections_.contains({p.section, p.args.size()})) {
      throw StateError("no section '" + p.section + "' with " + std::to_string(p.args.size()) +
                       " parameter(s) has been added");
    }
  }
  messages_.clear();
  const auto start = Clock::now();
  try {
    control_->ground(clingoParts(parts));
  } catch (const std::exception& e) {
    failGround(e, parts);
  }
  groundSeconds_ += secondsSince(start);
  externalLiterals_.clear();
  ++groundCalls_;
  for (const auto& m : messages_.messages()) {
    log_.debug("{}", m);
  }
  Operation op{.kind = Kind::Ground, .parts = parts};
  program_.push_back(op);
  record(op);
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
  control_->release_external(externalLiteral(atom, "unregister"));
  externals_.erase(atom);
  externalLiterals_.erase(atom);
  Operation op{.kind = Kind::Release, .symbols = {atom}};
  program_.push_back(op);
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
  program_.push_back(op);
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

void KnowledgeBaseCore::replay(Clingo::Control& control, const Operation& op) {
  switch (op.kind) {
    case Kind::Configure: {
      auto entry = control.configuration();
      std::size_t start = 0;
      while (start <= op.key.size()) {
        const auto end = std::min(op.key.find('.', start), op.key.size());
        entry = entry[op.key.substr(start, end - start).c_str()];
        start = end + 1;
      }
      entry = op.value.c_str();
      break;
    }
    case Kind::Add: {
      auto params = cStrings(op.params);
      control.add(op.section.c_str(), Clingo::StringSpan{params.data(), params.size()},
                  op.text.c_str());
      break;
    }
    case Kind::Ground:
      control.ground(clingoParts(op.parts));
      break;
    case Kind::Release:
      control.release_external(op.symbols.at(0));
      break;
    case Kind::Extend: {
      const auto& q = query(op.id);
      addRewritten(control, *q.rewritten);
      control.ground({{q.rewritten->section.c_str(), {}}});
      break;
    }
    default:
      break;
  }
}

void KnowledgeBaseCore::rebuild() {
  auto fresh = makeControl();
  try {
    for (const auto& op : program_) {
      replay(*fresh, op);
    }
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
    // Every operation replayed here once succeeded, so this is a bug, not bad input.
    throw StateError(std::string("rebuilding the knowledge base failed: ") + e.what());
  }
  control_ = std::move(fresh);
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
    const auto path = journal_->path();
    journal_.reset();
    Journal::write(path, liveRecords(), options_.syncJournal);
    journal_ =
        std::make_unique<Journal>(path, std::filesystem::file_size(path), options_.syncJournal);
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
  }
}

std::vector<Operation> KnowledgeBaseCore::liveRecords() const {
  std::vector<Operation> out;
  for (auto op : program_) {
    if (op.kind == Kind::Extend) {
      const auto& q = query(op.id);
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
    if (!q.extension) {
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
  if (contents.tornTail) {
    log_.warn("{}: ignored a torn last record ({})", path.string(), *contents.tornTail);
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
  }
}

}  // namespace knowteam::kb
