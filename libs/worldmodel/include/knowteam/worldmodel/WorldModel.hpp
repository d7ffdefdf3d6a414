#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/core/Clock.hpp"
#include "knowteam/core/Logger.hpp"
#include "knowteam/core/Time.hpp"
#include "knowteam/worldmodel/Buffer.hpp"
#include "knowteam/worldmodel/KnowledgeSink.hpp"
#include "knowteam/worldmodel/Node.hpp"
#include "knowteam/worldmodel/Sinks.hpp"

namespace knowteam {
class ConfigNode;
}

namespace knowteam::worldmodel {

class NodeRegistry;

// How one node has fared, for monitors.
struct NodeStatistics {
  std::string name;
  Trigger trigger = Trigger::newInput();
  std::uint64_t runs = 0;    // runs, failed ones included
  std::uint64_t errors = 0;  // runs that threw
  std::string lastError;     // the last run's error; empty once a run succeeds
  std::optional<TimePoint> lastRun;
};

// A world model (thesis §5.2): information buffers and the processing graph of nodes that read
// and write them and feed the blackboard and the knowledge base.
//
// The graph is checked when a node is added (addNode): every buffer it names must exist, a buffer
// has at most one writing node, and the nodes never form a cycle. So the graph is valid at any
// time and step() never fails for its shape. Buffers therefore come before the nodes using them.
//
// Buffers may be written from any thread at any time. step() and read() may be called from any
// thread; the graph runs one node at a time (a lock serialises them). The lock is held while the
// step's knowledge goes to the knowledge base, so knowledge-base query callbacks must not call
// step() or read(); they may add to buffers. A node must not call step().
class WorldModel {
 public:
  using Sinks = worldmodel::Sinks;

  WorldModel(Clock& clock, Sinks sinks, Logger log = {});
  ~WorldModel();
  WorldModel(const WorldModel&) = delete;
  WorldModel& operator=(const WorldModel&) = delete;

  // A buffer of the newest `capacity` values of T, valid for maxAge (zero: forever). InputError
  // for a name already taken, capacity 0 or a negative age.
  template <class T>
  Buffer<T>& addBuffer(std::string name, std::size_t capacity, Duration maxAge) {
    auto buffer = std::make_unique<Buffer<T>>(std::move(name), capacity, maxAge, clock_);
    return static_cast<Buffer<T>&>(insertBuffer(std::move(buffer)));
  }
  // StateError for an unknown name (listing the known ones) or another value type (naming the
  // buffer and both types).
  template <class T>
  Buffer<T>& buffer(const std::string& name) {
    return bufferAs<T>(findBuffer(name));
  }
  BufferBase& findBuffer(const std::string& name) const;
  bool hasBuffer(const std::string& name) const;
  std::vector<std::string> bufferNames() const;

  // InputError naming the node (and the buffers or nodes concerned) when: the name is empty or
  // taken; a buffer it names does not exist; it writes a buffer another node writes; it would
  // close a cycle; a new-input node has no inputs; an on-demand node has no outputs.
  void addNode(NodeSpec spec, std::unique_ptr<Node> node);

  // Runs every node that is due now, in dependency order (a node that writes buffer B runs before
  // the nodes that read B, so they see its output in the same step), then hands the collected
  // externals and facts to the knowledge base. On-demand nodes run only when read.
  void step();

  // Runs the on-demand node writing `buffer` (and the on-demand nodes it reads from) first, then
  // returns the buffer's newest valid value. A node runs at most once per clock instant for the
  // same input versions.
  template <class T>
  std::optional<T> read(const std::string& name) {
    refresh(name);
    return buffer<T>(name).newestValidValue();
  }
  // Runs the on-demand producer of `buffer`, if there is one.
  void refresh(const std::string& buffer);

  // When step() next has something to do (a rate node due, a wake-up, input not yet seen);
  // nullopt when only new input can make a node due.
  std::optional<TimePoint> nextWakeUp() const;
  // Called on the adding thread after any value is added to any buffer (outside every lock of
  // the world model), e.g. to wake the thread that steps. It must not call step() itself.
  void setInputListener(std::function<void(const std::string& buffer)> listener);

  // Builds buffers, nodes and mappings from an agent configuration's `worldModel:` section
  // (docs/formats/world-model.md). Every error is an InputError with file, line and key; the world
  // model is then partly built and should be discarded.
  void configure(const ConfigNode& section, const NodeRegistry& registry);

  std::vector<NodeStatistics> statistics() const;  // in the order nodes were added
  NodeStatistics statistics(const std::string& node) const;
  // The nodes in the order a step runs them.
  std::vector<std::string> runOrder() const;
  // nullopt without a knowledge base.
  std::optional<KnowledgeStatistics> knowledgeStatistics() const;
  std::vector<Clingo::Symbol> rejectedExternals() const;

  Clock& clock() const { return clock_; }
  const Sinks& sinks() const { return sinks_; }

 private:
  struct Graph;
  BufferBase& insertBuffer(std::unique_ptr<BufferBase> buffer);
  void bufferAdded(const BufferBase& buffer);

  Clock& clock_;
  Sinks sinks_;
  Logger log_;
  std::unique_ptr<Graph> graph_;
};

}  // namespace knowteam::worldmodel
