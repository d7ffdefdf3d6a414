#include "knowteam/worldmodel/WorldModel.hpp"

#include <algorithm>
#include <atomic>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <queue>
#include <set>

#include "knowteam/core/Error.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::worldmodel {

namespace {

std::string joined(const std::vector<std::string>& names, const char* separator = ", ") {
  std::string out;
  for (const auto& n : names) {
    out += (out.empty() ? "" : separator) + n;
  }
  return out.empty() ? "none" : out;
}

InputError nodeError(const std::string& node, const std::string& message) {
  return InputError(message, Location::ofElement("node " + node));
}

}  // namespace

struct WorldModel::Graph final : detail::NodeHost {
  struct Slot {
    NodeSpec spec;
    std::unique_ptr<Node> node;
    std::vector<BufferBase*> inputs;
    std::vector<BufferBase*> outputs;
    std::vector<std::uint64_t> seen;         // input versions the last run started with
    std::optional<TimePoint> rateDue;        // Rate: the next run
    std::optional<TimePoint> wakeAt;         // asked for by the last run
    std::optional<TimePoint> requestedWake;  // asked for by the current run
    std::optional<TimePoint> lastRun;
    std::vector<std::uint64_t> lastRunVersions;
  };

  explicit Graph(WorldModel& owner) : model(owner) {
    if (owner.sinks_.knowledge) {
      sink.emplace(*owner.sinks_.knowledge, owner.log_);
    }
  }

  // --- NodeHost ---------------------------------------------------------------------------
  BufferBase& inputOf(std::size_t node, const std::string& buffer) override {
    const std::size_t i = indexIn(slots[node].spec.inputs, node, buffer, "input");
    if (const auto w = onDemandWriter(buffer)) {
      ensureFresh(*w, *activeNow);
    }
    return *slots[node].inputs[i];
  }
  BufferBase& outputOf(std::size_t node, const std::string& buffer) override {
    return *slots[node].outputs[indexIn(slots[node].spec.outputs, node, buffer, "output")];
  }
  engine::Blackboard* blackboard() override { return model.sinks_.blackboard; }
  KnowledgeSink* knowledge() override { return sink ? &*sink : nullptr; }
  void wakeAt(std::size_t node, TimePoint time) override {
    auto& wake = slots[node].requestedWake;
    wake = wake ? std::min(*wake, time) : time;
  }
  const NodeSpec& spec(std::size_t node) const override { return slots[node].spec; }
  const Logger& log() const override { return model.log_; }

  std::size_t indexIn(const std::vector<std::string>& names, std::size_t node,
                      const std::string& buffer, const char* what) const {
    const auto it = std::find(names.begin(), names.end(), buffer);
    if (it == names.end()) {
      throw StateError("node '" + slots[node].spec.name + "' did not declare " + what + " '" +
                           buffer + "' (its " + what + "s: " + joined(names) + ")",
                       Location::ofElement("node " + slots[node].spec.name));
    }
    return static_cast<std::size_t>(it - names.begin());
  }

  std::optional<std::size_t> onDemandWriter(const std::string& buffer) const {
    const auto it = writerOf.find(buffer);
    if (it == writerOf.end() || slots[it->second].spec.trigger.kind() != Trigger::Kind::OnDemand) {
      return std::nullopt;
    }
    return it->second;
  }

  // --- running ----------------------------------------------------------------------------
  std::vector<std::uint64_t> versions(const Slot& s) const {
    std::vector<std::uint64_t> out;
    out.reserve(s.inputs.size());
    for (const auto* b : s.inputs) {
      out.push_back(b->version());
    }
    return out;
  }

  bool hasNewInput(const Slot& s) const {
    for (std::size_t j = 0; j < s.inputs.size(); ++j) {
      // An on-demand node's output is pulled when read, never pushed.
      if (!onDemandWriter(s.spec.inputs[j]) && s.inputs[j]->version() != s.seen[j]) {
        return true;
      }
    }
    return false;
  }

  static bool rateDue(const Slot& s, TimePoint now) {
    return s.spec.trigger.kind() == Trigger::Kind::Rate && (!s.rateDue || now >= *s.rateDue);
  }

  bool due(const Slot& s, TimePoint now) const {
    switch (s.spec.trigger.kind()) {
      case Trigger::Kind::OnDemand:
        return false;
      case Trigger::Kind::Rate:
        return rateDue(s, now) || (s.wakeAt && now >= *s.wakeAt);
      case Trigger::Kind::NewInput:
        return hasNewInput(s) || (s.wakeAt && now >= *s.wakeAt);
    }
    return false;
  }

  static void advanceRate(Slot& s, TimePoint now) {
    const Duration period = s.spec.trigger.period();
    if (!s.rateDue) {
      s.rateDue = now + period;
      return;
    }
    *s.rateDue += period;
    if (*s.rateDue <= now) {  // the step came late: run once, keep the phase, do not catch up
      *s.rateDue += ((now - *s.rateDue) / period + 1) * period;
    }
  }

  void runNode(std::size_t i, TimePoint now) {
    Slot& s = slots[i];
    const auto before = versions(s);
    const bool wasRateDue = rateDue(s, now);
    s.requestedWake.reset();
    NodeContext context(*this, i, now);
    std::string error;
    try {
      s.node->run(context);
    } catch (const std::exception& e) {
      error = e.what();
      if (error.empty()) {
        error = "an exception without a message";
      }
    } catch (...) {
      error = "an exception that is not a std::exception";
    }
    s.wakeAt = s.requestedWake;
    s.seen = before;
    s.lastRun = now;
    s.lastRunVersions = before;
    if (wasRateDue) {
      advanceRate(s, now);
    }
    record(i, error, now);
  }

  void record(std::size_t i, const std::string& error, TimePoint now) {
    std::lock_guard lock(statsMutex);
    NodeStatistics& st = stats[i];
    ++st.runs;
    st.lastRun = now;
    if (!error.empty()) {
      ++st.errors;
      if (error != st.lastError) {  // a node failing every step logs once, not every step
        model.log_.error("world model node '{}' failed (failure {}): {}", st.name, st.errors,
                         error);
      }
    } else if (!st.lastError.empty()) {
      model.log_.info("world model node '{}' runs without error again", st.name);
    }
    st.lastError = error;
  }

  void ensureFresh(std::size_t w, TimePoint now) {
    for (const auto& input : slots[w].spec.inputs) {
      if (const auto upstream = onDemandWriter(input)) {
        ensureFresh(*upstream, now);
      }
    }
    const Slot& s = slots[w];
    if (s.lastRun == now && s.lastRunVersions == versions(s)) {
      return;  // read twice in one instant with nothing new: the output is as fresh as it gets
    }
    runNode(w, now);
  }

  // Marks a (possibly nested) run of the graph; the outermost hands the knowledge over.
  class Activation {
   public:
    Activation(Graph& graph, TimePoint now) : graph_(graph) {
      if (graph_.depth++ == 0) {
        graph_.activeNow = now;
      }
    }
    ~Activation() {
      if (--graph_.depth == 0) {
        graph_.activeNow.reset();
        if (graph_.sink) {
          graph_.sink->flush();
        }
      }
    }
    Activation(const Activation&) = delete;
    Activation& operator=(const Activation&) = delete;

   private:
    Graph& graph_;
  };

  TimePoint instant() const { return activeNow ? *activeNow : model.clock_.now(); }

  // --- shape --------------------------------------------------------------------------------
  BufferBase* bufferOrThrow(const std::string& node, const std::string& name,
                            const char* verb) const {
    std::lock_guard lock(buffersMutex);
    const auto it = buffers.find(name);
    if (it == buffers.end()) {
      throw nodeError(node, "node '" + node + "' " + verb + " buffer '" + name +
                                "', which no one declared (buffers: " + bufferNamesLocked() + ")");
    }
    return it->second.get();
  }

  std::string bufferNamesLocked() const {
    std::vector<std::string> names;
    for (const auto& [name, b] : buffers) {
      names.push_back(name);
    }
    return joined(names);
  }

  // Edges writer -> reader, by buffer; with the candidate `extra` node included.
  std::vector<std::vector<std::pair<std::size_t, std::string>>> successors() const {
    std::vector<std::vector<std::pair<std::size_t, std::string>>> out(slots.size());
    for (std::size_t r = 0; r < slots.size(); ++r) {
      for (const auto& b : slots[r].spec.inputs) {
        if (const auto it = writerOf.find(b); it != writerOf.end()) {
          out[it->second].emplace_back(r, b);
        }
      }
    }
    return out;
  }

  // A path from `start` back to itself, as "a -> b -> a (through buffers x, y)"; empty if none.
  std::string cycleThrough(std::size_t start) const {
    const auto next = successors();
    std::map<std::size_t, std::pair<std::size_t, std::string>> parent;  // node -> (from, buffer)
    std::queue<std::size_t> todo;
    todo.push(start);
    while (!todo.empty()) {
      const std::size_t n = todo.front();
      todo.pop();
      for (const auto& [m, buffer] : next[n]) {
        if (parent.count(m)) {
          continue;
        }
        parent[m] = {n, buffer};
        if (m == start) {
          return describeCycle(start, parent);
        }
        todo.push(m);
      }
    }
    return {};
  }

  std::string describeCycle(
      std::size_t start,
      const std::map<std::size_t, std::pair<std::size_t, std::string>>& parent) const {
    std::vector<std::string> nodes{slots[start].spec.name};
    std::vector<std::string> through;
    std::size_t n = start;
    do {
      const auto& [from, buffer] = parent.at(n);
      through.insert(through.begin(), buffer);
      nodes.insert(nodes.begin(), slots[from].spec.name);
      n = from;
    } while (n != start);
    return joined(nodes, " -> ") + " (through buffers " + joined(through) + ")";
  }

  // Kahn's algorithm; ties in the order nodes were added, so the run order is reproducible.
  std::vector<std::size_t> topologicalOrder() const {
    const auto next = successors();
    std::vector<std::size_t> indegree(slots.size(), 0);
    for (const auto& edges : next) {
      for (const auto& [m, buffer] : edges) {
        ++indegree[m];
      }
    }
    std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> ready;
    for (std::size_t n = 0; n < slots.size(); ++n) {
      if (indegree[n] == 0) {
        ready.push(n);
      }
    }
    std::vector<std::size_t> out;
    while (!ready.empty()) {
      const std::size_t n = ready.top();
      ready.pop();
      out.push_back(n);
      for (const auto& [m, buffer] : next[n]) {
        if (--indegree[m] == 0) {
          ready.push(m);
        }
      }
    }
    return out;
  }

  // --- adding nodes -------------------------------------------------------------------------
  void checkSpec(const NodeSpec& spec, bool hasNode) const {
    const std::string& name = spec.name;
    if (name.empty()) {
      throw InputError("a world model node needs a name");
    }
    if (!hasNode) {
      throw nodeError(name, "node '" + name + "' has no implementation (nullptr)");
    }
    if (byName.count(name)) {
      throw nodeError(name, "there is a node named '" + name + "' already");
    }
    checkUnique(name, spec.inputs, "input");
    checkUnique(name, spec.outputs, "output");
    if (spec.trigger.kind() == Trigger::Kind::NewInput && spec.inputs.empty()) {
      throw nodeError(name, "node '" + name + "' runs on new input but reads no buffer");
    }
    if (spec.trigger.kind() == Trigger::Kind::OnDemand && spec.outputs.empty()) {
      throw nodeError(name,
                      "node '" + name + "' runs on demand but writes no buffer one could read");
    }
  }

  static void checkUnique(const std::string& node, const std::vector<std::string>& names,
                          const char* what) {
    std::set<std::string> seen;
    for (const auto& b : names) {
      if (!seen.insert(b).second) {
        throw nodeError(node, "node '" + node + "' names " + what + " '" + b + "' twice");
      }
    }
  }

  // The buffers of a new node; a buffer with a writer already is refused.
  Slot resolve(const NodeSpec& spec) const {
    const std::string& name = spec.name;
    Slot slot;
    for (const auto& b : spec.inputs) {
      slot.inputs.push_back(bufferOrThrow(name, b, "reads"));
    }
    for (const auto& b : spec.outputs) {
      slot.outputs.push_back(bufferOrThrow(name, b, "writes"));
      if (const auto it = writerOf.find(b); it != writerOf.end()) {
        throw nodeError(name, "buffer '" + b + "' is written by node '" +
                                  slots[it->second].spec.name + "' already; node '" + name +
                                  "' cannot write it too (a buffer has one writing node)");
      }
      if (std::find(spec.inputs.begin(), spec.inputs.end(), b) != spec.inputs.end()) {
        throw nodeError(
            name, "node '" + name + "' reads buffer '" + b + "', which it writes itself: a cycle");
      }
    }
    slot.seen.assign(slot.inputs.size(), 0);
    return slot;
  }

  // Adds the node unless it closes a cycle; then nothing changes.
  void insert(Slot slot) {
    const std::size_t index = slots.size();
    slots.push_back(std::move(slot));
    const NodeSpec& spec = slots[index].spec;
    for (const auto& b : spec.outputs) {
      writerOf[b] = index;
    }
    if (const auto cycle = cycleThrough(index); !cycle.empty()) {
      const std::string name = spec.name;
      for (const auto& b : spec.outputs) {
        writerOf.erase(b);
      }
      slots.pop_back();
      throw nodeError(name, "adding node '" + name + "' would make a cycle: " + cycle);
    }
    byName[spec.name] = index;
    order = topologicalOrder();
    std::lock_guard lock(statsMutex);
    stats.push_back(NodeStatistics{spec.name, spec.trigger, 0, 0, {}, std::nullopt});
  }

  WorldModel& model;
  mutable std::mutex buffersMutex;
  std::map<std::string, std::unique_ptr<BufferBase>> buffers;

  mutable std::recursive_mutex runMutex;  // a node may read the world model it runs in
  std::deque<Slot> slots;                 // stable references while nodes run
  std::vector<std::size_t> order;
  std::map<std::string, std::size_t> writerOf;
  std::map<std::string, std::size_t> byName;
  std::optional<KnowledgeSink> sink;
  int depth = 0;
  std::optional<TimePoint> activeNow;

  mutable std::mutex statsMutex;
  std::vector<NodeStatistics> stats;

  mutable std::mutex listenerMutex;
  std::shared_ptr<const std::function<void(const std::string&)>> listener;

  // The idle fast path of step(): additions to any buffer so far, the count a full step began
  // with, and until when (clock ns) no rate, wake-up or first run is due. While both hold, a step
  // has nothing to do and returns after two atomic loads and the clock.
  std::atomic<std::uint64_t> additions{0};
  std::atomic<std::uint64_t> stepAdditions{~std::uint64_t{0}};
  std::atomic<std::int64_t> quietUntil{std::numeric_limits<std::int64_t>::min()};
  std::vector<std::size_t> stepOrder;  // the order a step runs, reused (no allocation a step)

  // The earliest time (clock ns) a node is due without more new input; max: none (after a full
  // step, and for nextWakeUp()).
  std::int64_t nextDueWithoutInput(TimePoint now) const {
    std::int64_t next = std::numeric_limits<std::int64_t>::max();
    const auto consider = [&](TimePoint t) { next = std::min(next, t.time_since_epoch().count()); };
    for (const auto& slot : slots) {
      const auto kind = slot.spec.trigger.kind();
      if (kind == Trigger::Kind::OnDemand) {
        continue;
      }
      if (slot.wakeAt) {
        consider(*slot.wakeAt);
      }
      if (kind == Trigger::Kind::Rate) {
        consider(slot.rateDue ? *slot.rateDue : now);
      } else if (hasNewInput(slot)) {
        consider(now);
      }
    }
    return next;
  }
};

WorldModel::WorldModel(Clock& clock, Sinks sinks, Logger log)
    : clock_(clock), sinks_(sinks), log_(std::move(log)), graph_(std::make_unique<Graph>(*this)) {}

WorldModel::~WorldModel() = default;

// ---- buffers ----------------------------------------------------------------------------------

BufferBase& WorldModel::insertBuffer(std::unique_ptr<BufferBase> buffer) {
  buffer->setAddListener([this](const BufferBase& b) { bufferAdded(b); });
  std::lock_guard lock(graph_->buffersMutex);
  const std::string name = buffer->name();
  if (name.empty()) {
    throw InputError("a buffer needs a name");
  }
  auto [it, inserted] = graph_->buffers.emplace(name, std::move(buffer));
  if (!inserted) {
    throw InputError("there is a buffer named '" + name + "' already",
                     Location::ofElement("buffer " + name));
  }
  return *it->second;
}

BufferBase& WorldModel::findBuffer(const std::string& name) const {
  std::lock_guard lock(graph_->buffersMutex);
  const auto it = graph_->buffers.find(name);
  if (it == graph_->buffers.end()) {
    throw StateError(
        "no buffer named '" + name + "' (buffers: " + graph_->bufferNamesLocked() + ")",
        Location::ofElement("buffer " + name));
  }
  return *it->second;
}

bool WorldModel::hasBuffer(const std::string& name) const {
  std::lock_guard lock(graph_->buffersMutex);
  return graph_->buffers.count(name) > 0;
}

std::vector<std::string> WorldModel::bufferNames() const {
  std::lock_guard lock(graph_->buffersMutex);
  std::vector<std::string> names;
  for (const auto& [name, b] : graph_->buffers) {
    names.push_back(name);
  }
  return names;
}

void WorldModel::setInputListener(std::function<void(const std::string& buffer)> listener) {
  auto shared =
      listener
          ? std::make_shared<const std::function<void(const std::string&)>>(std::move(listener))
          : nullptr;
  std::lock_guard lock(graph_->listenerMutex);
  graph_->listener = std::move(shared);
}

void WorldModel::bufferAdded(const BufferBase& buffer) {
  graph_->additions.fetch_add(1, std::memory_order_acq_rel);
  std::shared_ptr<const std::function<void(const std::string&)>> listener;
  {
    std::lock_guard lock(graph_->listenerMutex);
    listener = graph_->listener;
  }
  if (listener) {
    (*listener)(buffer.name());
  }
}

// ---- nodes ------------------------------------------------------------------------------------

void WorldModel::addNode(NodeSpec spec, std::unique_ptr<Node> node) {
  std::lock_guard lock(graph_->runMutex);
  graph_->checkSpec(spec, node != nullptr);
  Graph::Slot slot = graph_->resolve(spec);
  slot.spec = std::move(spec);
  slot.node = std::move(node);
  graph_->insert(std::move(slot));
  graph_->quietUntil.store(std::numeric_limits<std::int64_t>::min(), std::memory_order_release);
}

void WorldModel::step() {
  Graph& g = *graph_;
  const std::uint64_t additions = g.additions.load(std::memory_order_acquire);
  if (additions == g.stepAdditions.load(std::memory_order_acquire)) {
    const std::int64_t quiet = g.quietUntil.load(std::memory_order_acquire);
    if (quiet == std::numeric_limits<std::int64_t>::max() ||
        clock_.now().time_since_epoch().count() < quiet) {
      return;  // no buffer changed and nothing is due: the idle cycle of an agent
    }
  }
  std::lock_guard lock(g.runMutex);
  const TimePoint now = g.activeNow ? *g.activeNow : clock_.now();
  {
    Graph::Activation activation(g, now);
    g.stepOrder = g.order;  // a node might add nodes; this step runs those it began with
    for (const std::size_t i : g.stepOrder) {
      if (g.due(g.slots[i], now)) {
        g.runNode(i, now);
      }
    }
  }
  g.stepAdditions.store(additions, std::memory_order_release);
  g.quietUntil.store(g.nextDueWithoutInput(now), std::memory_order_release);
}

void WorldModel::refresh(const std::string& buffer) {
  (void)findBuffer(buffer);  // StateError for an unknown name
  std::lock_guard lock(graph_->runMutex);
  Graph& g = *graph_;
  const auto writer = g.onDemandWriter(buffer);
  if (!writer) {
    return;
  }
  const TimePoint now = g.instant();
  Graph::Activation activation(g, now);
  g.ensureFresh(*writer, now);
}

std::optional<TimePoint> WorldModel::nextWakeUp() const {
  std::lock_guard lock(graph_->runMutex);
  const std::int64_t next = graph_->nextDueWithoutInput(clock_.now());
  if (next == std::numeric_limits<std::int64_t>::max()) {
    return std::nullopt;
  }
  return TimePoint(Duration(next));
}

// ---- monitoring -------------------------------------------------------------------------------

std::vector<NodeStatistics> WorldModel::statistics() const {
  std::lock_guard lock(graph_->statsMutex);
  return graph_->stats;
}

NodeStatistics WorldModel::statistics(const std::string& node) const {
  std::lock_guard lock(graph_->statsMutex);
  for (const auto& s : graph_->stats) {
    if (s.name == node) {
      return s;
    }
  }
  throw StateError("no world model node named '" + node + "'", Location::ofElement("node " + node));
}

std::vector<std::string> WorldModel::runOrder() const {
  std::lock_guard lock(graph_->runMutex);
  std::vector<std::string> out;
  for (const std::size_t i : graph_->order) {
    out.push_back(graph_->slots[i].spec.name);
  }
  return out;
}

std::optional<KnowledgeStatistics> WorldModel::knowledgeStatistics() const {
  if (!graph_->sink) {
    return std::nullopt;
  }
  return graph_->sink->statistics();
}

std::vector<Clingo::Symbol> WorldModel::rejectedExternals() const {
  return graph_->sink ? graph_->sink->rejectedExternals() : std::vector<Clingo::Symbol>{};
}

}  // namespace knowteam::worldmodel
