#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "knowteam/core/Logger.hpp"
#include "knowteam/core/Time.hpp"
#include "knowteam/worldmodel/Buffer.hpp"
#include "knowteam/worldmodel/KnowledgeSink.hpp"

namespace knowteam::engine {
class Blackboard;
}

namespace knowteam::worldmodel {

// When a node runs (thesis §5.2): at a fixed rate, whenever one of its inputs got a new value, or
// on demand, when its output is read. Any node may also ask to run again at a time of its choice
// (NodeContext::wakeAt), which is how the mappings notice that an entry expired.
class Trigger {
 public:
  enum class Kind { Rate, NewInput, OnDemand };

  // hz > 0 and finite; InputError otherwise. The first run is at the first step, then every
  // 1/hz on the clock (a step that comes late runs the node once, without catching up).
  static Trigger rate(double hz);
  static Trigger newInput() { return Trigger(Kind::NewInput, 0.0); }
  static Trigger onDemand() { return Trigger(Kind::OnDemand, 0.0); }

  Kind kind() const { return kind_; }
  double hz() const { return hz_; }  // 0 unless Rate
  Duration period() const;           // zero unless Rate
  // "rate 10 Hz", "new input", "on demand".
  std::string toString() const;

  friend bool operator==(const Trigger&, const Trigger&) = default;

 private:
  Trigger(Kind kind, double hz) : kind_(kind), hz_(hz) {}
  Kind kind_;
  double hz_;
};

// A node as the graph sees it: its name, the buffers it reads and writes, and its trigger.
struct NodeSpec {
  std::string name;
  std::vector<std::string> inputs;
  std::vector<std::string> outputs;
  Trigger trigger = Trigger::newInput();
};

namespace detail {
// What a running node may reach; the world model implements it.
class NodeHost {
 public:
  virtual BufferBase& inputOf(std::size_t node, const std::string& buffer) = 0;
  virtual BufferBase& outputOf(std::size_t node, const std::string& buffer) = 0;
  virtual engine::Blackboard* blackboard() = 0;
  virtual KnowledgeSink* knowledge() = 0;
  virtual void wakeAt(std::size_t node, TimePoint time) = 0;
  virtual const NodeSpec& spec(std::size_t node) const = 0;
  virtual const Logger& log() const = 0;

 protected:
  ~NodeHost() = default;
};
}  // namespace detail

// Everything one run of a node may use. Valid only during that run.
class NodeContext {
 public:
  NodeContext(detail::NodeHost& host, std::size_t node, TimePoint now)
      : host_(host), node_(node), now_(now) {}

  // The time of this step: every node of a step sees the same instant.
  TimePoint now() const { return now_; }
  const NodeSpec& spec() const { return host_.spec(node_); }
  const Logger& log() const { return host_.log(); }

  // A declared input. If an on-demand node writes it, that node runs first. StateError for a
  // buffer the node did not declare, or one of another type (naming both types).
  template <class T>
  const Buffer<T>& input(const std::string& buffer) {
    return bufferAs<T>(host_.inputOf(node_, buffer));
  }
  // A declared output; StateError as for input().
  template <class T>
  Buffer<T>& output(const std::string& buffer) {
    return bufferAs<T>(host_.outputOf(node_, buffer));
  }
  // The engine's blackboard; StateError when the world model has none.
  engine::Blackboard& blackboard();
  // Externals and facts for the knowledge base, applied at the end of the step; StateError when
  // the world model has no knowledge base.
  KnowledgeSink& knowledge();
  // Run this node again once the clock reaches `time`, even without new input. Requests of one
  // run replace those of the last; the earliest of them counts.
  void wakeAt(TimePoint time) { host_.wakeAt(node_, time); }

 private:
  detail::NodeHost& host_;
  std::size_t node_;
  TimePoint now_;
};

// One algorithm of the processing graph: reads buffers, writes buffers, the blackboard or the
// knowledge base. An exception from run() is caught, logged, counted, and does not stop the other
// nodes; whatever the node wrote before it threw stays written.
class Node {
 public:
  virtual ~Node() = default;
  virtual void run(NodeContext& context) = 0;
};

}  // namespace knowteam::worldmodel
