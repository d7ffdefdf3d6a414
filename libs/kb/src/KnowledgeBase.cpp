#include "knowteam/kb/KnowledgeBase.hpp"

#include "KnowledgeBaseCore.hpp"
#include "Worker.hpp"

namespace knowteam::kb {

namespace {
KnowledgeBaseOptions withArgs(std::vector<std::string> clingoArgs, Logger log) {
  KnowledgeBaseOptions options;
  options.clingoArgs = std::move(clingoArgs);
  options.log = std::move(log);
  return options;
}
}  // namespace

KnowledgeBase::KnowledgeBase(KnowledgeBaseOptions options)
    : worker_(std::make_unique<Worker>(options.handOffSpin)) {
  // The Control is created on the worker thread that will own it.
  core_ = worker_->run([&] { return std::make_unique<KnowledgeBaseCore>(std::move(options)); });
}

KnowledgeBase::KnowledgeBase(std::vector<std::string> clingoArgs, Logger log)
    : KnowledgeBase(withArgs(std::move(clingoArgs), std::move(log))) {}

KnowledgeBase::~KnowledgeBase() {
  worker_->run([this] { core_.reset(); });
}

void KnowledgeBase::add(std::string_view section, const std::vector<std::string>& params,
                        std::string_view program, std::string_view origin) {
  const auto mark = changed();
  worker_->run(
      [&] { core_->add(std::string(section), params, std::string(program), std::string(origin)); });
}

void KnowledgeBase::ground(std::string_view section, const std::vector<Clingo::Symbol>& args) {
  ground({ProgramPart{std::string(section), args}});
}

void KnowledgeBase::ground(const std::vector<ProgramPart>& parts) {
  const auto mark = changed();
  worker_->run([&] { core_->ground(parts); });
}

bool KnowledgeBase::grounded(std::string_view section) const {
  return worker_->run([&] { return core_->grounded(std::string(section)); });
}

void KnowledgeBase::assignExternal(Clingo::Symbol atom, Clingo::TruthValue value) {
  const auto mark = changed();
  worker_->run([&] { core_->assignExternal(atom, value); });
}

void KnowledgeBase::assignExternals(
    const std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>>& values) {
  const auto mark = changed();
  worker_->run([&] { core_->assignExternals(values); });
}

void KnowledgeBase::releaseExternal(Clingo::Symbol atom) {
  const auto mark = changed();
  worker_->run([&] { core_->releaseExternal(atom); });
}

LessonOutcome KnowledgeBase::teach(const Lesson& lesson) {
  const auto mark = changed();
  return worker_->run([&] { return core_->teach(lesson); });
}

void KnowledgeBase::forget(Clingo::Symbol guard, const std::string& note) {
  const auto mark = changed();
  worker_->run([&] { core_->forget(guard, note); });
}

std::vector<TaughtLesson> KnowledgeBase::lessons() const {
  return worker_->run([&] { return core_->lessons(); });
}

SolveResult KnowledgeBase::solve(const SolveOptions& options) {
  return worker_->run([&] { return core_->solve(options); });
}

SolveResult KnowledgeBase::solve(std::size_t maxModels) {
  SolveOptions options;
  options.models = maxModels;
  return solve(options);
}

SolveResult KnowledgeBase::assignAndSolve(
    const std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>>& externals,
    const SolveOptions& options) {
  const auto mark = changed();
  return worker_->run([&] {
    core_->assignExternals(externals);
    return core_->solve(options);
  });
}

SolveResult KnowledgeBase::assignAndSolve(
    const std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>>& externals,
    std::size_t maxModels) {
  SolveOptions options;
  options.models = maxModels;
  return assignAndSolve(externals, options);
}

std::shared_ptr<const Snapshot> KnowledgeBase::snapshot() const {
  return core_->snapshot();
}

FilterAnswer KnowledgeBase::filter(const FilterQuery& query) const {
  return snapshot()->filter(query);
}

Truth KnowledgeBase::truthValue(Clingo::Symbol literal) const {
  return snapshot()->truthValue(literal);
}

QueryId KnowledgeBase::extend(std::string_view rules, const FilterQuery& templates,
                              Lifetime lifetime, QueryCallback callback, std::string_view origin,
                              const Budget& budget) {
  const auto mark = changed();
  return worker_->run([&] {
    return core_->extend(std::string(rules), templates, lifetime, std::move(callback),
                         std::string(origin), budget);
  });
}

std::string KnowledgeBase::extensionProgram(QueryId id) const {
  return worker_->run([&] { return core_->extensionProgram(id); });
}

void KnowledgeBase::setQueryActive(QueryId id, bool active) {
  const auto mark = changed();
  worker_->run([&] { core_->setQueryActive(id, active); });
}

FilterAnswer KnowledgeBase::extensionAnswer(QueryId id) const {
  const auto templates = worker_->run([&] { return core_->extensionTemplates(id); });
  const auto snap = snapshot();
  FilterAnswer answer;
  std::vector<IndexedModel> models;
  for (auto& atoms : snap->extensionAtoms(id)) {
    models.emplace_back(std::move(atoms));
  }
  if (templates.templates().empty()) {
    return FilterQuery({wildcard()}).apply(models);
  }
  return templates.apply(models);
}

QueryId KnowledgeBase::registerFilter(FilterQuery query, Lifetime lifetime,
                                      QueryCallback callback) {
  const auto mark = changed();
  return worker_->run(
      [&] { return core_->registerFilter(std::move(query), lifetime, std::move(callback)); });
}

void KnowledgeBase::subscribe(QueryId id, QueryCallback callback) {
  worker_->run([&] { core_->subscribe(id, std::move(callback)); });
}

void KnowledgeBase::unregister(QueryId id) {
  const auto mark = changed();
  worker_->run([&] { core_->unregister(id); });
}

std::vector<QueryId> KnowledgeBase::registeredQueries() const {
  return worker_->run([&] { return core_->registeredQueries(); });
}

void KnowledgeBase::configure(std::string_view key, std::string_view value) {
  worker_->run([&] { core_->configure(std::string(key), std::string(value)); });
}

Statistics KnowledgeBase::statistics() const {
  return worker_->run([&] { return core_->statistics(); });
}

void KnowledgeBase::compact() {
  const auto mark = changed();
  worker_->run([&] { core_->compact(); });
}

void KnowledgeBase::saveJournal(const std::filesystem::path& path) const {
  worker_->run([&] { core_->saveJournal(path); });
}

void KnowledgeBase::loadJournal(const std::filesystem::path& path) {
  const auto mark = changed();
  worker_->run([&] { core_->loadJournal(path); });
}

std::optional<std::string> KnowledgeBase::journalDamage() const {
  return worker_->run([&] { return core_->journalDamage(); });
}

}  // namespace knowteam::kb
