#pragma once

namespace knowteam::kb {
class KnowledgeBase;
}
namespace knowteam::engine {
class Blackboard;
}

namespace knowteam::worldmodel {

// Where a world model's nodes may write besides its buffers. Either may be absent; a node that
// writes to an absent one fails (counted and logged), and configuring a mapping that needs it is
// an error. Both must outlive the world model.
struct Sinks {
  kb::KnowledgeBase* knowledge = nullptr;
  engine::Blackboard* blackboard = nullptr;
};

}  // namespace knowteam::worldmodel
