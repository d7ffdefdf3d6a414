#include "knowteam/engine/runtime/Engine.hpp"

#include "../constraints/QueryService.hpp"
#include "RuleBook.hpp"

namespace knowteam::engine {

Engine::Engine(const model::Model& model, const ImplementationRegistry& registry, Clock& clock,
               EngineOptions options, Logger logger, EngineSeams seams)
    : model_(model),
      registry_(registry),
      clock_(clock),
      options_(std::move(options)),
      logger_(std::move(logger)),
      seams_(seams) {
  if (seams_.taskAllocator == nullptr) {
    ownTaskAllocator_ = std::make_unique<BestFirstTaskAllocator>();
    seams_.taskAllocator = ownTaskAllocator_.get();
  }
  if (seams_.roleAllocator == nullptr) {
    if (options_.role.empty()) {
      ownRoleAllocator_ = std::make_unique<CapabilityRoleAllocator>();
    } else {
      auto fixed = std::make_unique<StaticRoleAllocator>(options_.role);
      // Fail at construction, not in the first iteration, for an unknown role name.
      fixed->role(model_);
      ownRoleAllocator_ = std::move(fixed);
    }
    seams_.roleAllocator = ownRoleAllocator_.get();
  }
  if (seams_.syncModule == nullptr) {
    if (seams_.teamChannel != nullptr) {
      ownSyncModule_ =
          std::make_unique<TeamSyncModule>(*seams_.teamChannel, options_.agent, options_.sync);
    } else {
      ownSyncModule_ = std::make_unique<LocalSyncModule>();
    }
    seams_.syncModule = ownSyncModule_.get();
  }
  queries_ = std::make_unique<QueryService>(options_.agent, clock_);
  rules_ = std::make_unique<RuleBook>(*this);
  queries_->setComposer([this](const RunningPlan& behaviour, const Query& query, Solver& solver) {
    return rules_->compose(behaviour, query, solver);
  });
  if (seams_.teamChannel != nullptr) {
    seams_.teamChannel->setReceiver([this](const TeamMessage& message) {
      std::lock_guard lock(inboxMutex_);
      inbox_.push_back(message);
      ++received_;
    });
  }
}

Engine::~Engine() {
  stop();
  if (seams_.teamChannel != nullptr) {
    seams_.teamChannel->setReceiver({});
  }
  // The tree goes as in an iteration: no query reads it meanwhile (queries waiting give up, as
  // their behaviours are stopped).
  queries_->beginIteration();
  rules_.reset();
  queries_->endIteration();
}

namespace {

std::string missingText(const std::vector<std::string>& elements) {
  std::string text = std::to_string(elements.size()) + " element(s) without an implementation:";
  for (const auto& e : elements) {
    text += "\n  " + e;
  }
  return text;
}

}  // namespace

MissingImplementationError::MissingImplementationError(std::vector<std::string> elements)
    : InputError(missingText(elements)), elements_(std::move(elements)) {}

void Engine::step() {
  std::lock_guard lock(mutex_);
  queries_->beginIteration();
  try {
    rules_->iterate();
  } catch (...) {
    queries_->endIteration();
    throw;
  }
  queries_->endIteration();
}

void Engine::registerSolver(std::string name, std::shared_ptr<Solver> solver) {
  queries_->registerSolver(std::move(name), std::move(solver));
}

void Engine::start(double frequency) {
  if (frequency <= 0.0) {
    throw InputError("engine frequency must be positive, not " + std::to_string(frequency));
  }
  stop();
  const auto period =
      std::chrono::duration_cast<Duration>(std::chrono::duration<double>(1.0 / frequency));
  runner_ = std::jthread([this, period](std::stop_token stop) {
    TimePoint next = clock_.now();
    while (!stop.stop_requested()) {
      step();
      next += period;
      if (!clock_.sleepUntil(next, stop)) {
        return;
      }
    }
  });
}

void Engine::stop() {
  if (runner_.joinable()) {
    runner_.request_stop();
    runner_.join();
  }
}

void Engine::notifyTeamChanged() {
  std::lock_guard lock(mutex_);
  rules_->teamChanged();
}

Snapshot Engine::snapshot() const {
  std::lock_guard lock(mutex_);
  return rules_->snapshot();
}

std::uint64_t Engine::iteration() const {
  std::lock_guard lock(mutex_);
  return rules_->iteration();
}

const model::Role* Engine::role() const {
  std::lock_guard lock(mutex_);
  return rules_->role();
}

std::size_t Engine::receivedMessages() const {
  std::lock_guard lock(inboxMutex_);
  return received_;
}

void Engine::setCapabilities(std::map<std::string, std::string> capabilities) {
  std::lock_guard lock(mutex_);
  options_.capabilities = std::move(capabilities);
  rules_->capabilitiesChanged();
}

std::vector<AgentId> Engine::team() const {
  std::lock_guard lock(mutex_);
  return rules_->teamAgents();
}

const model::Role* Engine::roleOf(AgentId agent) const {
  std::lock_guard lock(mutex_);
  return rules_->roleOf(agent);
}

}  // namespace knowteam::engine
