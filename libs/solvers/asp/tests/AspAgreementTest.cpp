// ASP results across a team agree through shared knowledge (thesis §6.2: stable models are not
// clustered; the agents exchange knowledge directly, §9.2): two agents with their own knowledge
// bases answer the same query differently until one informs the other of what it knows.
#include <gtest/gtest.h>

#include "ProblemBuilder.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/dialogue/DialogueManager.hpp"
#include "knowteam/solvers/asp/AspSolver.hpp"

using namespace knowteam;
using namespace knowteam::solvers::asp;
using namespace knowteam::solvers::asp::testing;

namespace {

constexpr const char* kObjects =
    "object(cup). object(box). object(vase). weight(cup,2). weight(box,9). weight(vase,4).";

// One agent: its knowledge base, the ASP solver on it, and the heaviest object with a handle.
struct Agent {
  explicit Agent(const char* handles) {
    kb.add("base", {}, std::string(kObjects) + handles);
    kb.ground("base");
    kb.solve();
    x = build.variable("X");
    build.text("runtime condition 'Handle' of TransportHeavy",
               "object(X), hasHandle(X)\n#maximize { W,X : weight(X,W) }.", {{"X", x}});
    build.query(x);
  }
  std::string choice() {
    const auto s = solver.getSolution(build.problem());
    EXPECT_TRUE(s.found) << s.message;
    return s.found && s.values[0] ? s.values[0]->asSymbol().value_or("?") : "";
  }
  kb::KnowledgeBase kb;
  AspSolver solver{kb};
  ProblemBuilder build{solver};
  engine::SolverVariable* x = nullptr;
};

}  // namespace

TEST(AspAgreement, TeammatesAgreeOnceTheyShareWhatTheyKnow) {
  Agent first("hasHandle(cup). hasHandle(box).");
  Agent second("hasHandle(cup).");
  EXPECT_EQ(first.choice(), "box");
  EXPECT_EQ(second.choice(), "cup");  // it does not know that the box has a handle

  // The first tells the second (an Inform of a shared predicate from a teammate).
  dialogue::AccessPolicy policy;
  policy.sharedPredicates = {"hasHandle/1"};
  dialogue::TaskQueue tasks;
  SimulatedClock clock;
  const AgentId firstId(1);
  const AgentId secondId(2);
  dialogue::DialogueManager listener(secondId, second.kb, policy, tasks, clock);
  dialogue::SpeechAct inform;
  inform.id = 1;
  inform.sender = firstId;
  inform.receivers = {secondId};
  inform.performative = dialogue::Performative::Inform;
  inform.content = dialogue::Program{"hasHandle(box).", false};
  const auto reply =
      listener.handle(inform, dialogue::Peer{firstId, "first", "", dialogue::PeerRole::Teammate});
  const auto* status = std::get_if<dialogue::Status>(&reply.content);
  ASSERT_NE(status, nullptr);
  ASSERT_TRUE(status->accepted) << status->reason;

  EXPECT_EQ(second.choice(), "box");
  EXPECT_EQ(first.choice(), second.choice());
}
